#include "checker.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <functional>
#include <map>
#include <set>

#include "names.hpp"

namespace borg::gen {

std::optional<constant> typed_constant(const config& cfg, diagnostics& diag, const raw_value& v,
                                       const value_type& type, const std::string& what) {
    constant c;
    c.type = type;
    switch (type.base) {
        case base_type::boolean:
            if (v.kind == raw_value::boolean) {
                c.bool_value = v.bool_value;
                return c;
            }
            break;
        case base_type::integer:
            if (v.kind == raw_value::integer) {
                c.int_value = v.int_value;
                return c;
            }
            break;
        case base_type::floating:
            if (v.kind == raw_value::integer || v.kind == raw_value::floating) {
                c.float_value = v.kind == raw_value::integer ? static_cast<double>(v.int_value) : v.float_value;
                if (!std::isfinite(c.float_value)) {
                    diag.error(v.where, what + " must be a finite number");
                    return std::nullopt;
                }
                return c;
            }
            break;
        case base_type::string:
            if (v.kind == raw_value::string) {
                c.string_value = v.string_value;
                if (c.string_value.size() > type.capacity) {
                    // The capacity counts bytes; say so when they are not the characters.
                    std::size_t characters = 0;
                    for (char ch : c.string_value)
                        if ((static_cast<unsigned char>(ch) & 0xC0) != 0x80) ++characters;
                    const std::string length =
                        characters == c.string_value.size()
                            ? std::to_string(characters) + " characters long"
                            : std::to_string(c.string_value.size()) + " bytes long in UTF-8 (" +
                                  std::to_string(characters) + " characters)";
                    diag.error(v.where, what + " is " + length + ", more than the string capacity of " +
                                            std::to_string(type.capacity) +
                                            (characters == c.string_value.size() ? "" : " bytes"));
                    return std::nullopt;
                }
                return c;
            }
            break;
        case base_type::enumeration:
            if (v.kind == raw_value::string) {
                const auto& e = cfg.enumerations[static_cast<std::size_t>(type.enumeration)];
                auto it = std::find(e.members.begin(), e.members.end(), v.string_value);
                if (it == e.members.end()) {
                    diag.error(v.where, "'" + v.string_value + "' is not a member of enumeration '" + e.name + "'" +
                                            did_you_mean(v.string_value, e.members));
                    return std::nullopt;
                }
                c.enum_member = static_cast<int>(it - e.members.begin());
                return c;
            }
            break;
    }
    diag.error(v.where, what + " must be " +
                            (type.base == base_type::enumeration ? "a member of "
                             : type.base == base_type::integer   ? "an "
                                                                 : "a ") +
                            type_name(cfg, type));
    return std::nullopt;
}

namespace {

std::string join(const std::vector<std::string>& v, const char* sep = ".") {
    std::string out;
    for (const auto& s : v) out += (out.empty() ? "" : sep) + s;
    return out;
}

/// What a node computes and reads.
struct node_info {
    value_type type;
    bool is_string_literal = false;
    bool reads_memory = false;
    bool reads_child = false;
    bool has_query = false;
    std::size_t child_at = 0;  // offset of a child status, when reads_child
    bool reads_param = false;
    std::size_t param_at = 0;  // offset of a parameter, when reads_param
};

/// Where a condition is and what its names may refer to.
struct condition_scope {
    std::string what;                      // "postcondition of behavior 'goto_location'"
    const behavior* owner = nullptr;       // self.p refers to this behavior's parameters
    const implementation* impl = nullptr;  // preconditions: the implementation whose children are visible
    const behavior* children_of = nullptr; // postconditions/exceptions: every implementation of this behavior
};

class condition_checker {
public:
    condition_checker(const config& cfg, diagnostics& diag, condition& c, const condition_scope& scope)
        : cfg_(cfg), diag_(diag), c_(c), scope_(scope) {}

    void run() {
        if (!c_.valid) return;
        syntax_error se;
        if (!parse_condition(c_.text, c_.tree, se)) {
            diag_.error(c_.at(se.offset), se.message);
            c_.valid = false;
            return;
        }
        c_.node_types.assign(c_.tree.nodes.size(), value_type{});
        c_.node_refs.assign(c_.tree.nodes.size(), -1);
        c_.node_ref_kind.assign(c_.tree.nodes.size(), -1);
        const auto info = check(c_.tree.root);
        if (!info) {
            c_.valid = false;
            return;
        }
        if (info->type.base != base_type::boolean) {
            error(c_.tree.nodes[static_cast<std::size_t>(c_.tree.root)].begin,
                  (kind_word().front() == 'e' ? "an " : "a ") + kind_word() +
                      " must be true or false, but this condition is " + describe_type(*info));
            c_.valid = false;
        }
        if (failed_) c_.valid = false;
    }

private:
    const config& cfg_;
    diagnostics& diag_;
    condition& c_;
    const condition_scope& scope_;
    bool failed_ = false;
    int query_depth_ = 0;

    std::string kind_word() const {
        const auto sp = scope_.what.find(' ');
        return scope_.what.substr(0, sp);
    }

    void error(std::size_t offset, std::string message) {
        diag_.error(c_.at(offset), std::move(message));
        failed_ = true;
    }

    ast_node& node(int i) { return c_.tree.nodes[static_cast<std::size_t>(i)]; }

    std::string describe_type(const node_info& i) const {
        return i.is_string_literal ? "a string" : type_name(cfg_, i.type);
    }
    std::string source_of(int i) {
        const auto& n = node(i);
        return c_.text.substr(n.begin, n.end - n.begin);
    }
    std::string describe_operand(int i, const node_info& info) {
        if (info.is_string_literal) return "the string " + source_of(i);
        return describe_type(info) + " '" + source_of(i) + "'";
    }

    static bool is_number(const value_type& t) {
        return t.base == base_type::integer || t.base == base_type::floating;
    }

    std::optional<node_info> check(int index) {
        ast_node& n = node(index);
        std::optional<node_info> out;
        switch (n.kind) {
            case node_kind::bool_literal: out = node_info{{base_type::boolean}}; break;
            case node_kind::int_literal: out = node_info{{base_type::integer}}; break;
            case node_kind::float_literal: out = node_info{{base_type::floating}}; break;
            case node_kind::string_literal: {
                node_info i{{base_type::string}};
                i.is_string_literal = true;
                out = i;
                break;
            }
            case node_kind::path: out = check_path(index); break;
            case node_kind::index: out = check_index(index); break;
            case node_kind::child_status: out = check_child_status(index); break;
            case node_kind::memory_query: out = check_query(index); break;
            case node_kind::unary: out = check_unary(index); break;
            case node_kind::binary: out = check_binary(index); break;
        }
        if (out) c_.node_types[static_cast<std::size_t>(index)] = out->type;
        return out;
    }

    std::vector<std::string> memory_names() const {
        std::vector<std::string> v;
        for (auto& k : cfg_.memory) v.push_back(k.name);
        return v;
    }
    std::vector<std::string> param_names() const {
        std::vector<std::string> v;
        if (scope_.owner)
            for (auto& p : scope_.owner->params) v.push_back(p.name);
        return v;
    }

    /// A path; `array_base`: the path before '[' of an element, which may
    /// (must) be an array key. Anywhere else an array key is an error.
    std::optional<node_info> check_path(int index, bool array_base = false) {
        ast_node& n = node(index);
        const auto& segs = n.segments;
        const std::string dotted = join(segs);
        if (segs[0] == "self") {
            if (segs.size() == 1) {
                error(n.begin, "'self' alone is not a value; write self.<parameter> or self.<child>.finished()");
                return std::nullopt;
            }
            if (segs.size() == 3 && is_status_word(segs[2])) return child_status_named(index, segs[1], canonical_status(segs[2]));
            if (segs.size() == 2) return parameter_named(index, segs[1]);
            const std::string rest = join(std::vector<std::string>(segs.begin() + 1, segs.end()));
            for (auto& k : cfg_.memory)
                if (k.name == rest) {
                    error(n.begin, "memory keys are not under 'self'; write '" + rest + "'");
                    return std::nullopt;
                }
            error(n.begin, "'" + dotted + "' is neither a parameter (self.<name>) nor a child status (self.<child>.finished)");
            return std::nullopt;
        }
        if (segs[0] == "m" && segs.size() == 1) {
            error(n.begin, "'m' is the memory; query it with m.isnow(...) or m.wasever(...)");
            return std::nullopt;
        }
        for (std::size_t i = 0; i != cfg_.memory.size(); ++i) {
            if (cfg_.memory[i].name == dotted) {
                if (cfg_.memory[i].type.extent != 0 && !array_base) {
                    error(n.begin, "'" + dotted + "' is an array key (" + type_name(cfg_, cfg_.memory[i].type) +
                                       "); a condition reads one element of it: " + dotted + "[0] or " + dotted +
                                       "[self.<int parameter>]");
                    return std::nullopt;
                }
                c_.node_refs[static_cast<std::size_t>(index)] = static_cast<int>(i);
                c_.node_ref_kind[static_cast<std::size_t>(index)] = 0;
                node_info info{cfg_.memory[i].type};
                info.reads_memory = true;
                return info;
            }
        }
        if (segs.size() == 2 && is_status_word(segs[1])) return child_status_named(index, segs[0], canonical_status(segs[1]));
        if (segs[0] == "m") {
            error(n.begin, "'" + dotted + "' is not a memory query; use m.isnow(...) or m.wasever(...)");
            return std::nullopt;
        }
        std::string hint;
        // An enumeration member without quotes: kitchen, or location.kitchen.
        for (auto& e : cfg_.enumerations) {
            if (!hint.empty() || segs.size() > 2 || (segs.size() == 2 && segs[0] != e.name)) continue;
            for (std::size_t m = 0; m != e.members.size() && hint.empty(); ++m)
                if (segs.back() == e.members[m] || segs.back() == e.cpp_members[m])
                    hint = "; '" + e.members[m] + "' is a member of enumeration '" + e.name +
                           "': write it in quotes, '" + e.members[m] + "'";
        }
        if (hint.empty()) hint = did_you_mean(dotted, memory_names());
        if (hint.empty() && segs.size() == 1) {
            std::string lower;
            for (char ch : dotted) lower += static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
            if (lower == "true" || lower == "false")
                hint = std::string("; did you mean ") + (lower == "true" ? "'True'" : "'False'") + "?";
        }
        if (hint.empty() && segs.size() == 1) {
            const auto params = param_names();
            if (std::find(params.begin(), params.end(), dotted) != params.end())
                hint = "; did you mean the parameter 'self." + dotted + "'?";
        }
        if (hint.empty())
            hint = "; declare it in [memory], e.g. \"" + dotted + "\" = \"bool\"";
        error(n.begin, "undeclared memory key '" + dotted + "'" + hint);
        return std::nullopt;
    }

    /// key[i]: the key an array memory key, i an integer literal within its
    /// extent, an int parameter or an int memory key.
    std::optional<node_info> check_index(int index) {
        ast_node& n = node(index);
        const int ki = n.lhs, ii = n.rhs;
        ast_node& k = node(ki);
        const std::string dotted = join(k.segments);
        const std::string not_array = " is not an array memory key; only a key declared with a length, e.g. "
                                      "\"float[16]\", takes an index";
        if (k.segments[0] == "self") {
            error(k.begin, "'" + dotted + "'" + not_array);
            return std::nullopt;
        }
        auto key = check_path(ki, true);
        if (!key) return std::nullopt;
        if (c_.node_ref_kind[static_cast<std::size_t>(ki)] != 0) {
            error(k.begin, "'" + dotted + "'" + not_array);
            return std::nullopt;
        }
        const memory_key& mk = cfg_.memory[static_cast<std::size_t>(c_.node_refs[static_cast<std::size_t>(ki)])];
        if (mk.type.extent == 0) {
            error(k.begin, "'" + dotted + "' (" + type_name(cfg_, mk.type) + ")" + not_array);
            return std::nullopt;
        }
        const std::string range = "'" + dotted + "' (" + type_name(cfg_, mk.type) + ") has elements 0 to " +
                                  std::to_string(mk.type.extent - 1);
        c_.node_refs[static_cast<std::size_t>(index)] = c_.node_refs[static_cast<std::size_t>(ki)];
        c_.node_ref_kind[static_cast<std::size_t>(index)] = 0;
        node_info info{mk.type};
        info.type.extent = 0;
        info.reads_memory = true;
        ast_node& i = node(ii);
        const bool negated_literal = i.kind == node_kind::unary && i.oper == op::negate &&
                                     node(i.lhs).kind == node_kind::int_literal;
        if (i.kind == node_kind::int_literal || negated_literal) {
            const std::int64_t v = negated_literal ? -node(i.lhs).int_value : i.int_value;
            if (v < 0 || static_cast<std::uint64_t>(v) >= mk.type.extent) {
                error(i.begin, "index " + std::to_string(v) + " is outside the array: " + range);
                return std::nullopt;
            }
            c_.node_types[static_cast<std::size_t>(ii)] = {base_type::integer};
            return info;
        }
        if (i.kind != node_kind::path && i.kind != node_kind::float_literal && i.kind != node_kind::bool_literal &&
            i.kind != node_kind::string_literal) {
            error(i.begin, "an index is an integer, an int parameter (self.<name>) or an int memory key, not an "
                           "expression: '" + source_of(ii) + "'");
            return std::nullopt;
        }
        auto idx = check(ii);
        if (!idx) return std::nullopt;
        if (idx->type.base != base_type::integer || idx->is_string_literal || idx->reads_child) {
            error(i.begin, "an index must be an int, but " + describe_operand(ii, *idx) + " is not");
            return std::nullopt;
        }
        info.reads_param = idx->reads_param;
        info.param_at = idx->param_at;
        return info;
    }

    std::optional<node_info> parameter_named(int index, const std::string& name) {
        ast_node& n = node(index);
        const behavior* b = scope_.owner;
        for (std::size_t i = 0; b && i != b->params.size(); ++i) {
            if (b->params[i].name == name) {
                c_.node_refs[static_cast<std::size_t>(index)] = static_cast<int>(i);
                c_.node_ref_kind[static_cast<std::size_t>(index)] = 1;
                node_info info{b->params[i].type};
                info.reads_param = true;
                info.param_at = n.begin;
                return info;
            }
        }
        const std::string owner = b ? b->name : "?";
        const std::string near = nearest_name(name, param_names());
        std::string hint = near.empty() ? std::string{} : "; did you mean 'self." + near + "'?";
        if (hint.empty() && b && b->params.empty())
            hint = "; behavior '" + owner + "' declares no parameters (params = { " + name + " = \"<type>\" })";
        else if (hint.empty())
            hint = "; declare it in params of behavior '" + owner + "'";
        for (auto& k : cfg_.memory)
            if (k.name == name && hint.find("did you mean") == std::string::npos) hint = "; did you mean the memory key '" + name + "'?";
        error(n.begin, "undeclared parameter 'self." + name + "' of behavior '" + owner + "'" + hint);
        return std::nullopt;
    }

    std::optional<node_info> check_child_status(int index) {
        ast_node& n = node(index);
        std::vector<std::string> segs = n.segments;
        if (!segs.empty() && segs[0] == "self") segs.erase(segs.begin());
        if (segs.size() != 1) {
            error(n.begin, "'" + join(n.segments) + "' is not a child; a child is named by one name, e.g. grab.finished()");
            return std::nullopt;
        }
        return child_status_named(index, segs[0], n.text);
    }

    // `child` by value: callers pass a segment of n.segments, which is
    // replaced below (self.grab.finished freed 'grab' before it was read).
    std::optional<node_info> child_status_named(int index, const std::string child, const std::string& status) {
        ast_node& n = node(index);
        n.kind = node_kind::child_status;
        n.segments = {child};
        n.text = status;
        c_.node_ref_kind[static_cast<std::size_t>(index)] = 2;
        if (scope_.impl) {
            if (!scope_.impl->children_declared || !has_child(*scope_.impl, child)) {
                error(n.begin, "implementation '" + scope_.impl->name + "' has no child '" + child + "'" +
                                   child_hint(*scope_.impl, child));
                return std::nullopt;
            }
        } else if (scope_.children_of) {
            for (auto& impl : scope_.children_of->implementations) {
                if (!impl.children_declared) continue;  // declared in C++: checked when it is compiled
                if (!has_child(impl, child)) {
                    error(n.begin, "the " + scope_.what + " names child '" + child + "', which implementation '" +
                                       impl.name + "' does not have" + child_hint(impl, child));
                    return std::nullopt;
                }
            }
        }
        node_info info{{base_type::boolean}};
        info.reads_child = true;
        info.child_at = n.begin;
        return info;
    }

    static bool has_child(const implementation& impl, const std::string& name) {
        for (auto& c : impl.children)
            if (c.name == name) return true;
        return false;
    }

    static std::string child_hint(const implementation& impl, const std::string& name) {
        std::vector<std::string> names;
        for (auto& c : impl.children) names.push_back(c.name);
        std::string hint = did_you_mean(name, names);
        if (names.empty()) return hint + " (it has no children)";
        return hint + " (its children: " + join(names, ", ") + ")";
    }

    std::optional<node_info> check_query(int index) {
        ast_node& n = node(index);
        const std::string q = "m." + n.text + "(...)";
        if (query_depth_ > 0) {
            error(n.begin, q + " cannot stand inside another memory query");
            return std::nullopt;
        }
        ++query_depth_;
        const auto inner = check(n.lhs);
        --query_depth_;
        if (!inner) return std::nullopt;
        if (inner->reads_child) {
            error(inner->child_at, "a child's status cannot stand inside " + q + "; put it outside the memory query");
            return std::nullopt;
        }
        if (inner->type.base != base_type::boolean) {
            error(node(n.lhs).begin, q + " needs a condition that is true or false, but this is " + describe_type(*inner));
            return std::nullopt;
        }
        if (n.text == "wasever" && inner->reads_param) {
            error(inner->param_at, "m.wasever(...) cannot read a parameter: its latch is kept by the memory for all "
                                   "instances alike; compare the parameter outside m.wasever");
            return std::nullopt;
        }
        if (!inner->reads_memory) {
            error(n.begin, q + " reads no memory key: '" + source_of(n.lhs) +
                               "' does not depend on memory; write it without m." + n.text);
            return std::nullopt;
        }
        node_info info{{base_type::boolean}};
        info.reads_memory = true;
        info.has_query = true;
        return info;
    }

    std::optional<node_info> check_unary(int index) {
        ast_node& n = node(index);
        auto a = check(n.lhs);
        if (!a) return std::nullopt;
        if (n.oper == op::logical_not) {
            if (a->type.base != base_type::boolean) {
                error(node(n.lhs).begin, "'not' needs true or false, but " + describe_operand(n.lhs, *a) + " is not");
                return std::nullopt;
            }
            node_info r = *a;
            r.is_string_literal = false;
            return r;
        }
        if (!is_number(a->type) || a->is_string_literal) {
            error(node(n.lhs).begin, "unary '-' needs a number, but " + describe_operand(n.lhs, *a) + " is not");
            return std::nullopt;
        }
        return a;
    }

    /// A string literal compared with an enumeration becomes its member.
    bool retype_literal_as_member(int lit_index, const value_type& enum_type) {
        ast_node& lit = node(lit_index);
        const auto& e = cfg_.enumerations[static_cast<std::size_t>(enum_type.enumeration)];
        auto it = std::find(e.members.begin(), e.members.end(), lit.text);
        if (it == e.members.end()) {
            error(lit.begin, "'" + lit.text + "' is not a member of enumeration '" + e.name + "' (" +
                                 join(e.members, ", ") + ")" + did_you_mean(lit.text, e.members));
            return false;
        }
        c_.node_types[static_cast<std::size_t>(lit_index)] = enum_type;
        c_.node_refs[static_cast<std::size_t>(lit_index)] = static_cast<int>(it - e.members.begin());
        return true;
    }

    std::optional<node_info> check_binary(int index) {
        ast_node& n = node(index);
        const op o = n.oper;
        const int li = n.lhs, ri = n.rhs;
        auto a = check(li);
        auto b = check(ri);
        if (!a || !b) return std::nullopt;
        node_info r;
        r.reads_memory = a->reads_memory || b->reads_memory;
        r.reads_child = a->reads_child || b->reads_child;
        r.child_at = a->reads_child ? a->child_at : b->child_at;
        r.has_query = a->has_query || b->has_query;
        r.reads_param = a->reads_param || b->reads_param;
        r.param_at = a->reads_param ? a->param_at : b->param_at;
        const std::string sym = op_symbol(o);
        if (o == op::logical_and || o == op::logical_or) {
            for (auto [i, info] : {std::pair{li, *a}, std::pair{ri, *b}}) {
                if (info.type.base != base_type::boolean || info.is_string_literal) {
                    error(node(i).begin, "'" + sym + "' needs true or false on both sides, but " +
                                             describe_operand(i, info) + " is not; compare it first, e.g. (" +
                                             source_of(i) + " > 0)");
                    return std::nullopt;
                }
            }
            r.type = {base_type::boolean};
            return r;
        }
        if (o == op::plus || o == op::minus || o == op::times || o == op::divide) {
            for (auto [i, info] : {std::pair{li, *a}, std::pair{ri, *b}}) {
                if (!is_number(info.type) || info.is_string_literal) {
                    error(node(i).begin, "'" + sym + "' needs numbers (int or float), but " +
                                             describe_operand(i, info) + " is not a number");
                    return std::nullopt;
                }
            }
            r.type = {a->type.base == base_type::integer && b->type.base == base_type::integer ? base_type::integer
                                                                                              : base_type::floating};
            return r;
        }
        // comparisons
        r.type = {base_type::boolean};
        const bool ordering = o == op::less || o == op::less_equal || o == op::greater || o == op::greater_equal;
        if (ordering) {
            for (auto [i, info] : {std::pair{li, *a}, std::pair{ri, *b}}) {
                if (!is_number(info.type) || info.is_string_literal) {
                    error(node(i).begin, "'" + sym + "' compares numbers only, but " + describe_operand(i, info) +
                                             " is not a number");
                    return std::nullopt;
                }
            }
            return r;
        }
        if (is_number(a->type) && is_number(b->type) && !a->is_string_literal && !b->is_string_literal) return r;
        if (a->type.base == base_type::enumeration && b->is_string_literal)
            return retype_literal_as_member(ri, a->type) ? std::optional{r} : std::nullopt;
        if (b->type.base == base_type::enumeration && a->is_string_literal)
            return retype_literal_as_member(li, b->type) ? std::optional{r} : std::nullopt;
        if (a->type == b->type) return r;
        error(node(ri).begin, "type mismatch: '" + sym + "' compares " + describe_operand(li, *a) + " with " +
                                  describe_operand(ri, *b));
        return std::nullopt;
    }
};

void check_children(config& cfg, diagnostics& diag) {
    std::vector<std::string> behavior_names;
    for (auto& b : cfg.behaviors) behavior_names.push_back(b.name);
    for (auto& b : cfg.behaviors) {
        for (auto& impl : b.implementations) {
            for (auto& c : impl.children) {
                auto it = std::find(behavior_names.begin(), behavior_names.end(), c.behavior);
                if (it == behavior_names.end()) {
                    diag.error(c.behavior_where, "child '" + c.name + "' uses undeclared behavior '" + c.behavior + "'" +
                                                     did_you_mean(c.behavior, behavior_names));
                    continue;
                }
                c.behavior_index = static_cast<int>(it - behavior_names.begin());
            }
        }
    }
    for (auto& b : cfg.behaviors) {
        for (auto& impl : b.implementations) {
            for (auto& c : impl.children) {
                if (c.behavior_index < 0) continue;
                const behavior& cb = cfg.behaviors[static_cast<std::size_t>(c.behavior_index)];
                std::vector<std::string> names;
                for (auto& p : cb.params) names.push_back(p.name);
                for (auto& rp : c.raw_params) {
                    auto pit = std::find_if(cb.params.begin(), cb.params.end(), [&](const parameter& p) { return p.name == rp.name; });
                    if (pit == cb.params.end()) {
                        diag.error(rp.name_where, "behavior '" + cb.name + "' has no parameter '" + rp.name + "'" +
                                                      did_you_mean(rp.name, names));
                    }
                }
                for (auto& p : cb.params) {
                    auto rit = std::find_if(c.raw_params.begin(), c.raw_params.end(), [&](const raw_param& r) { return r.name == p.name; });
                    if (rit == c.raw_params.end()) {
                        if (p.default_value) c.params.emplace_back(p.name, *p.default_value);
                        else diag.error(c.where, "child '" + c.name + "' (behavior '" + cb.name + "') needs parameter '" + p.name + "', which has no default");
                        continue;
                    }
                    if (auto k = typed_constant(cfg, diag, rit->value, p.type, "parameter '" + p.name + "' of child '" + c.name + "'"))
                        c.params.emplace_back(p.name, *k);
                }
            }
        }
    }
}

void check_containment(const config& cfg, diagnostics& diag) {
    std::vector<int> color(cfg.behaviors.size(), 0);  // 0 not seen, 1 on the current path, 2 done
    std::vector<std::size_t> path;
    std::function<void(std::size_t)> visit = [&](std::size_t b) {
        color[b] = 1;
        path.push_back(b);
        for (auto& impl : cfg.behaviors[b].implementations) {
            for (auto& c : impl.children) {
                if (c.behavior_index < 0) continue;
                const auto next = static_cast<std::size_t>(c.behavior_index);
                if (color[next] == 1) {
                    std::string chain;
                    auto from = std::find(path.begin(), path.end(), next);
                    for (auto it = from; it != path.end(); ++it) chain += cfg.behaviors[*it].name + " -> ";
                    chain += cfg.behaviors[next].name;
                    diag.error(c.behavior_where, "behavior '" + cfg.behaviors[next].name + "' contains itself: " + chain +
                                                     " (through child '" + c.name + "' of implementation '" + impl.name + "')");
                } else if (color[next] == 0) {
                    visit(next);
                }
            }
        }
        path.pop_back();
        color[b] = 2;
    };
    for (std::size_t b = 0; b != cfg.behaviors.size(); ++b)
        if (color[b] == 0) visit(b);
}

}  // namespace

void check_config(config& cfg, diagnostics& diag, const std::string& namespace_name) {
    check_generated_names(cfg, namespace_name, diag);
    check_children(cfg, diag);
    check_containment(cfg, diag);
    for (auto& b : cfg.behaviors) {
        condition_scope post{"postcondition of behavior '" + b.name + "'", &b, nullptr, &b};
        condition_checker(cfg, diag, b.postcondition, post).run();
        for (auto& e : b.exceptions) {
            condition_scope ex{"exception of behavior '" + b.name + "'", &b, nullptr, &b};
            condition_checker(cfg, diag, e, ex).run();
        }
        for (auto& impl : b.implementations)
            for (auto& c : impl.children) {
                condition_scope pre{"precondition of child '" + c.name + "' of implementation '" + impl.name + "'", &b, &impl, nullptr};
                condition_checker(cfg, diag, c.precondition, pre).run();
            }
    }
}

std::vector<std::size_t> children_first_order(const config& cfg) {
    std::vector<std::size_t> order;
    std::vector<int> state(cfg.behaviors.size(), 0);
    std::function<void(std::size_t)> visit = [&](std::size_t b) {
        if (state[b] != 0) return;
        state[b] = 1;
        for (auto& impl : cfg.behaviors[b].implementations)
            for (auto& c : impl.children)
                if (c.behavior_index >= 0) visit(static_cast<std::size_t>(c.behavior_index));
        state[b] = 2;
        order.push_back(b);
    };
    for (std::size_t b = 0; b != cfg.behaviors.size(); ++b) visit(b);
    return order;
}

}  // namespace borg::gen
