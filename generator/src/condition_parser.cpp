#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>

#include "condition_ast.hpp"

namespace borg::gen {

const char* op_symbol(op o) noexcept {
    switch (o) {
        case op::equal: return "==";
        case op::not_equal: return "!=";
        case op::less: return "<";
        case op::less_equal: return "<=";
        case op::greater: return ">";
        case op::greater_equal: return ">=";
        case op::plus: return "+";
        case op::minus: return "-";
        case op::times: return "*";
        case op::divide: return "/";
        case op::logical_and: return "and";
        case op::logical_or: return "or";
        case op::logical_not: return "not";
        case op::negate: return "-";
        case op::none: break;
    }
    return "?";
}

bool is_status_word(const std::string& w) noexcept {
    return w == "finished" || w == "is_finished" || w == "failed" || w == "is_failed" || w == "running" ||
           w == "is_running";
}

std::string canonical_status(const std::string& w) { return w.rfind("is_", 0) == 0 ? w.substr(3) : w; }

namespace {

enum class tok { end, name, integer, floating, string, lparen, rparen, lbracket, rbracket, dot, oper };

struct token {
    tok kind = tok::end;
    op oper = op::none;
    std::size_t begin = 0, end = 0;
    std::string text;  // name or string value
    std::int64_t int_value = 0;
    double float_value = 0;
};

bool name_start(char c) { return std::isalpha(static_cast<unsigned char>(c)) || c == '_'; }
bool name_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }
bool digit(char c) { return c >= '0' && c <= '9'; }

struct failure {
    syntax_error error;
};

class parser {
public:
    parser(const std::string& text, condition_tree& tree) : s_(text), tree_(tree) {}

    bool run(syntax_error& error) {
        try_parse();
        if (failed_) error = error_;
        return !failed_;
    }

private:
    static constexpr int max_depth = 100;

    const std::string& s_;
    condition_tree& tree_;
    std::size_t pos_ = 0;
    token cur_;
    bool failed_ = false;
    syntax_error error_;
    int depth_guard_level_ = 0;
    std::vector<int> depth_;  // per node: the depth of its subtree

    void fail(std::size_t offset, std::string message) {
        if (failed_) return;
        failed_ = true;
        error_ = {offset, std::move(message)};
    }

    void try_parse() {
        advance();
        if (failed_) return;
        if (cur_.kind == tok::end) {
            fail(0, "empty condition; write True or False for a constant");
            return;
        }
        const int root = parse_or();
        if (failed_) return;
        if (cur_.kind == tok::name && cur_.text == "is") {
            fail(cur_.begin, "'is' is not an operator; write '==' to compare (and '!=' for 'is not')");
            return;
        }
        if (cur_.kind != tok::end) {
            fail(cur_.begin, "unexpected " + describe(cur_) + " after the end of the condition");
            return;
        }
        tree_.root = root;
    }

    static std::string describe(const token& t) {
        switch (t.kind) {
            case tok::end: return "end of condition";
            case tok::name: return "'" + t.text + "'";
            case tok::integer:
            case tok::floating: return "number";
            case tok::string: return "string";
            case tok::lparen: return "'('";
            case tok::rparen: return "')'";
            case tok::lbracket: return "'['";
            case tok::rbracket: return "']'";
            case tok::dot: return "'.'";
            case tok::oper: return std::string("'") + op_symbol(t.oper) + "'";
        }
        return "token";
    }

    // ------------------------------------------------------------ lexer
    void advance() {
        if (failed_) return;
        while (pos_ < s_.size() && (s_[pos_] == ' ' || s_[pos_] == '\t' || s_[pos_] == '\n' || s_[pos_] == '\r'))
            ++pos_;
        cur_ = token{};
        cur_.begin = pos_;
        if (pos_ >= s_.size()) {
            cur_.kind = tok::end;
            cur_.end = pos_;
            return;
        }
        const char c = s_[pos_];
        auto two = [&](char next) { return pos_ + 1 < s_.size() && s_[pos_ + 1] == next; };
        auto oper = [&](op o, std::size_t len) {
            cur_.kind = tok::oper;
            cur_.oper = o;
            pos_ += len;
        };
        if (name_start(c)) {
            while (pos_ < s_.size() && name_char(s_[pos_])) ++pos_;
            cur_.kind = tok::name;
            cur_.text = s_.substr(cur_.begin, pos_ - cur_.begin);
            if (cur_.text == "and") cur_ = token{tok::oper, op::logical_and, cur_.begin, 0, cur_.text};
            else if (cur_.text == "or") cur_ = token{tok::oper, op::logical_or, cur_.begin, 0, cur_.text};
            else if (cur_.text == "not") cur_ = token{tok::oper, op::logical_not, cur_.begin, 0, cur_.text};
        } else if (digit(c) || (c == '.' && pos_ + 1 < s_.size() && digit(s_[pos_ + 1]))) {
            lex_number();
        } else if (c == '\'' || c == '"') {
            lex_string(c);
        } else if (c == '(') {
            cur_.kind = tok::lparen;
            ++pos_;
        } else if (c == ')') {
            cur_.kind = tok::rparen;
            ++pos_;
        } else if (c == '[') {
            cur_.kind = tok::lbracket;
            ++pos_;
        } else if (c == ']') {
            cur_.kind = tok::rbracket;
            ++pos_;
        } else if (c == '.') {
            cur_.kind = tok::dot;
            ++pos_;
        } else if (c == '=') {
            if (two('=')) oper(op::equal, 2);
            else return fail(pos_, "'=' is assignment, not a comparison; write '==' to compare");
        } else if (c == '!') {
            if (two('=')) oper(op::not_equal, 2);
            else return fail(pos_, "'!' is not an operator here; write 'not' to negate");
        } else if (c == '<') {
            two('=') ? oper(op::less_equal, 2) : oper(op::less, 1);
        } else if (c == '>') {
            two('=') ? oper(op::greater_equal, 2) : oper(op::greater, 1);
        } else if (c == '+') {
            oper(op::plus, 1);
        } else if (c == '-') {
            oper(op::minus, 1);
        } else if (c == '*') {
            oper(op::times, 1);
        } else if (c == '/') {
            oper(op::divide, 1);
        } else if (c == '&') {
            return fail(pos_, "'&' is not an operator here; write 'and'");
        } else if (c == '|') {
            return fail(pos_, "'|' is not an operator here; write 'or'");
        } else if (static_cast<unsigned char>(c) >= 0x80) {
            std::size_t len = 1;
            while (pos_ + len < s_.size() && (static_cast<unsigned char>(s_[pos_ + len]) & 0xC0) == 0x80) ++len;
            const std::string ch = s_.substr(pos_, len);
            if (ch == "\xE2\x80\x98" || ch == "\xE2\x80\x99" || ch == "\xE2\x80\x9C" || ch == "\xE2\x80\x9D")
                return fail(pos_, "typographic quote '" + ch + "' in condition; write ' or \" around text");
            return fail(pos_, "unexpected character '" + ch +
                                  "' in condition; names use ASCII letters, digits and '_'");
        } else if (static_cast<unsigned char>(c) < 0x20 || static_cast<unsigned char>(c) == 0x7f) {
            return fail(pos_, "unexpected character in condition (code " +
                                  std::to_string(static_cast<unsigned char>(c)) + ")");
        } else {
            return fail(pos_, std::string("unexpected character '") + c + "' in condition");
        }
        cur_.end = pos_;
    }

    void lex_number() {
        const std::size_t begin = pos_;
        bool is_float = false;
        while (pos_ < s_.size() && digit(s_[pos_])) ++pos_;
        if (pos_ < s_.size() && s_[pos_] == '.') {
            is_float = true;
            ++pos_;
            while (pos_ < s_.size() && digit(s_[pos_])) ++pos_;
        }
        if (pos_ < s_.size() && (s_[pos_] == 'e' || s_[pos_] == 'E')) {
            std::size_t p = pos_ + 1;
            if (p < s_.size() && (s_[p] == '+' || s_[p] == '-')) ++p;
            if (p < s_.size() && digit(s_[p])) {
                is_float = true;
                pos_ = p;
                while (pos_ < s_.size() && digit(s_[pos_])) ++pos_;
            }
        }
        if (pos_ < s_.size() && (name_char(s_[pos_]) || s_[pos_] == '.')) {
            std::size_t stop = pos_;
            while (stop < s_.size() && (name_char(s_[stop]) || s_[stop] == '.')) ++stop;
            return fail(begin, "malformed number '" + s_.substr(begin, stop - begin) + "'");
        }
        const std::string text = s_.substr(begin, pos_ - begin);
        if (is_float) {
            errno = 0;
            const double v = std::strtod(text.c_str(), nullptr);
            if (errno == ERANGE && std::isinf(v)) return fail(begin, "float literal " + text + " is out of range");
            cur_.kind = tok::floating;
            cur_.float_value = v;
        } else {
            std::int64_t v = 0;
            for (char d : text) {
                if (__builtin_mul_overflow(v, 10, &v) || __builtin_add_overflow(v, d - '0', &v))
                    return fail(begin, "integer literal " + text + " is out of range (64-bit)");
            }
            cur_.kind = tok::integer;
            cur_.int_value = v;
        }
    }

    void lex_string(char quote) {
        const std::size_t begin = pos_++;
        std::string value;
        while (true) {
            if (pos_ >= s_.size()) return fail(begin, "unterminated string literal");
            const char c = s_[pos_];
            if (c == quote) {
                ++pos_;
                break;
            }
            if (c == '\\') {
                if (pos_ + 1 >= s_.size()) return fail(begin, "unterminated string literal");
                const char e = s_[pos_ + 1];
                switch (e) {
                    case '\\': value += '\\'; break;
                    case '\'': value += '\''; break;
                    case '"': value += '"'; break;
                    case 'n': value += '\n'; break;
                    case 't': value += '\t'; break;
                    default: return fail(pos_, std::string("unknown escape '\\") + e + "' in string literal");
                }
                pos_ += 2;
                continue;
            }
            value += c;
            ++pos_;
        }
        cur_.kind = tok::string;
        cur_.text = std::move(value);
    }

    // ------------------------------------------------------------ parser
    int add(ast_node n) {
        // The checker and the emitter recurse over the tree: a long chain such
        // as 1 + 1 + ... + 1 is as deep as it is long, so its depth is limited
        // like the nesting of parentheses.
        int depth = 0;  // a leaf; an operator is one level above its operands
        for (int child : {n.lhs, n.rhs})
            if (child >= 0) depth = std::max(depth, depth_[static_cast<std::size_t>(child)] + 1);
        if (depth > max_depth)
            fail(n.rhs >= 0 ? tree_.nodes[static_cast<std::size_t>(n.rhs)].begin : n.begin,
                 "condition is nested too deeply (more than 100 levels of operators or parentheses)");
        depth_.push_back(depth);
        tree_.nodes.push_back(std::move(n));
        return static_cast<int>(tree_.nodes.size() - 1);
    }

    int binary(op o, int lhs, int rhs) {
        ast_node n;
        n.kind = node_kind::binary;
        n.oper = o;
        n.lhs = lhs;
        n.rhs = rhs;
        n.begin = tree_.nodes[static_cast<std::size_t>(lhs)].begin;
        n.end = tree_.nodes[static_cast<std::size_t>(rhs)].end;
        return add(std::move(n));
    }

    struct depth_guard {
        parser& p;
        explicit depth_guard(parser& q) : p(q) {
            if (++p.depth_guard_level_ > max_depth) p.fail(p.cur_.begin, "condition is nested too deeply (more than 100 levels)");
        }
        ~depth_guard() { --p.depth_guard_level_; }
    };

    int parse_or() {
        depth_guard guard(*this);
        if (failed_) return -1;
        int lhs = parse_and();
        while (!failed_ && cur_.kind == tok::oper && cur_.oper == op::logical_or) {
            advance();
            const int rhs = parse_and();
            if (failed_) return -1;
            lhs = binary(op::logical_or, lhs, rhs);
        }
        return failed_ ? -1 : lhs;
    }

    int parse_and() {
        int lhs = parse_not();
        while (!failed_ && cur_.kind == tok::oper && cur_.oper == op::logical_and) {
            advance();
            const int rhs = parse_not();
            if (failed_) return -1;
            lhs = binary(op::logical_and, lhs, rhs);
        }
        return failed_ ? -1 : lhs;
    }

    int parse_not() {
        if (cur_.kind == tok::oper && cur_.oper == op::logical_not) {
            depth_guard guard(*this);
            if (failed_) return -1;
            const std::size_t begin = cur_.begin;
            advance();
            const int operand = parse_not();
            if (failed_) return -1;
            ast_node n;
            n.kind = node_kind::unary;
            n.oper = op::logical_not;
            n.lhs = operand;
            n.begin = begin;
            n.end = tree_.nodes[static_cast<std::size_t>(operand)].end;
            return add(std::move(n));
        }
        return parse_comparison();
    }

    static bool is_comparison(const token& t) {
        return t.kind == tok::oper && (t.oper == op::equal || t.oper == op::not_equal || t.oper == op::less ||
                                       t.oper == op::less_equal || t.oper == op::greater ||
                                       t.oper == op::greater_equal);
    }

    int parse_comparison() {
        const int lhs = parse_sum();
        if (failed_ || !is_comparison(cur_)) return failed_ ? -1 : lhs;
        const op o = cur_.oper;
        advance();
        const int rhs = parse_sum();
        if (failed_) return -1;
        if (is_comparison(cur_)) {
            fail(cur_.begin, "comparisons cannot be chained; write (a < b) and (b < c)");
            return -1;
        }
        return binary(o, lhs, rhs);
    }

    int parse_sum() {
        int lhs = parse_product();
        while (!failed_ && cur_.kind == tok::oper && (cur_.oper == op::plus || cur_.oper == op::minus)) {
            const op o = cur_.oper;
            advance();
            const int rhs = parse_product();
            if (failed_) return -1;
            lhs = binary(o, lhs, rhs);
        }
        return failed_ ? -1 : lhs;
    }

    int parse_product() {
        int lhs = parse_unary();
        while (!failed_ && cur_.kind == tok::oper && (cur_.oper == op::times || cur_.oper == op::divide)) {
            const op o = cur_.oper;
            advance();
            const int rhs = parse_unary();
            if (failed_) return -1;
            lhs = binary(o, lhs, rhs);
        }
        return failed_ ? -1 : lhs;
    }

    int parse_unary() {
        if (cur_.kind == tok::oper && cur_.oper == op::minus) {
            depth_guard guard(*this);
            if (failed_) return -1;
            const std::size_t begin = cur_.begin;
            advance();
            const int operand = parse_unary();
            if (failed_) return -1;
            ast_node n;
            n.kind = node_kind::unary;
            n.oper = op::negate;
            n.lhs = operand;
            n.begin = begin;
            n.end = tree_.nodes[static_cast<std::size_t>(operand)].end;
            return add(std::move(n));
        }
        return parse_primary();
    }

    int parse_primary() {
        if (failed_) return -1;
        ast_node n;
        n.begin = cur_.begin;
        n.end = cur_.end;
        switch (cur_.kind) {
            case tok::integer:
                n.kind = node_kind::int_literal;
                n.int_value = cur_.int_value;
                advance();
                return add(std::move(n));
            case tok::floating:
                n.kind = node_kind::float_literal;
                n.float_value = cur_.float_value;
                advance();
                return add(std::move(n));
            case tok::string:
                n.kind = node_kind::string_literal;
                n.text = cur_.text;
                advance();
                return add(std::move(n));
            case tok::lparen: {  // one level: parse_or's guard
                const std::size_t open = cur_.begin;
                advance();
                if (cur_.kind == tok::rparen) {
                    fail(cur_.begin, "empty parentheses; expected a condition inside");
                    return -1;
                }
                const int inner = parse_or();
                if (failed_) return -1;
                if (cur_.kind != tok::rparen) {
                    fail(cur_.kind == tok::end ? open : cur_.begin,
                         cur_.kind == tok::end ? "'(' is never closed" : "expected ')' but found " + describe(cur_));
                    return -1;
                }
                advance();
                return inner;
            }
            case tok::name: return parse_path();
            case tok::end: fail(cur_.begin, "the condition ends where a value was expected"); return -1;
            case tok::oper:
                fail(cur_.begin, std::string("expected a value before '") + op_symbol(cur_.oper) + "'");
                return -1;
            default: fail(cur_.begin, "expected a value but found " + describe(cur_)); return -1;
        }
    }

    int parse_path() {
        ast_node n;
        n.begin = cur_.begin;
        n.segments.push_back(cur_.text);
        n.end = cur_.end;
        advance();
        while (!failed_ && cur_.kind == tok::dot) {
            advance();
            if (failed_) return -1;
            if (cur_.kind != tok::name) {
                fail(cur_.begin, "expected a name after '.'");
                return -1;
            }
            n.segments.push_back(cur_.text);
            n.end = cur_.end;
            advance();
        }
        if (failed_) return -1;
        const auto& segs = n.segments;
        const std::string dotted = join(segs);
        const bool is_query = segs.size() == 2 && segs[0] == "m" && (segs[1] == "isnow" || segs[1] == "wasever");
        if (cur_.kind == tok::lparen) {
            const std::size_t open = cur_.begin;
            if (is_query) {  // one level: parse_or's guard
                advance();
                if (cur_.kind == tok::rparen) {
                    fail(cur_.begin, "m." + segs[1] + "(...) needs a condition inside the parentheses");
                    return -1;
                }
                const int inner = parse_or();
                if (failed_) return -1;
                if (cur_.kind != tok::rparen) {
                    fail(cur_.kind == tok::end ? open : cur_.begin,
                         cur_.kind == tok::end ? "'(' of m." + segs[1] + " is never closed"
                                               : "expected ')' but found " + describe(cur_));
                    return -1;
                }
                n.end = cur_.end;
                advance();
                n.kind = node_kind::memory_query;
                n.text = segs[1];
                n.lhs = inner;
                return add(std::move(n));
            }
            if (segs.size() >= 2 && segs[0] == "m") {
                fail(n.begin, "'" + dotted + "' is not a memory query; use m.isnow(...) or m.wasever(...)");
                return -1;
            }
            if (segs.size() >= 2 && is_status_word(segs.back())) {
                advance();
                if (cur_.kind != tok::rparen) {
                    fail(cur_.begin, "'" + segs.back() + "()' takes no arguments");
                    return -1;
                }
                n.end = cur_.end;
                advance();
                n.kind = node_kind::child_status;
                n.text = canonical_status(segs.back());
                n.segments.pop_back();
                return add(std::move(n));
            }
            fail(open, "'" + dotted +
                           "' cannot be called; the calls are m.isnow(...), m.wasever(...) and a child's "
                           "status such as grab.finished()");
            return -1;
        }
        if (is_query) {
            fail(n.end, "m." + segs[1] + " needs a condition in parentheses: m." + segs[1] + "(...)");
            return -1;
        }
        if (segs.size() == 1 && (segs[0] == "True" || segs[0] == "true" || segs[0] == "False" || segs[0] == "false")) {
            n.kind = node_kind::bool_literal;
            n.bool_value = segs[0] == "True" || segs[0] == "true";
            return add(std::move(n));
        }
        n.kind = node_kind::path;
        if (cur_.kind == tok::lbracket) return parse_index(add(std::move(n)));
        return add(std::move(n));
    }

    /// path '[' condition ']': one element of an array memory key.
    int parse_index(int path) {
        depth_guard guard(*this);
        if (failed_) return -1;
        const std::size_t open = cur_.begin;
        advance();
        if (cur_.kind == tok::rbracket) {
            fail(cur_.begin, "'[]' needs an index inside: an integer, an int parameter (self.<name>) or an int "
                             "memory key");
            return -1;
        }
        const int inner = parse_or();
        if (failed_) return -1;
        if (cur_.kind != tok::rbracket) {
            fail(cur_.kind == tok::end ? open : cur_.begin,
                 cur_.kind == tok::end ? "'[' is never closed" : "expected ']' but found " + describe(cur_));
            return -1;
        }
        ast_node n;
        n.kind = node_kind::index;
        n.begin = tree_.nodes[static_cast<std::size_t>(path)].begin;
        n.end = cur_.end;
        n.lhs = path;
        n.rhs = inner;
        advance();
        if (failed_) return -1;
        if (cur_.kind == tok::lbracket) {
            fail(cur_.begin, "an array memory key takes one index; arrays of arrays are not supported");
            return -1;
        }
        return add(std::move(n));
    }

    static std::string join(const std::vector<std::string>& segs) {
        std::string out;
        for (const auto& s : segs) out += (out.empty() ? "" : ".") + s;
        return out;
    }
};

}  // namespace

bool parse_condition(const std::string& text, condition_tree& out, syntax_error& error) {
    out = condition_tree{};
    parser p(text, out);
    return p.run(error);
}

}  // namespace borg::gen
