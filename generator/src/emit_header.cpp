#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string_view>
#include <vector>

#include "checker.hpp"
#include "emit.hpp"

namespace borg::gen {

namespace {

/// The length of the valid UTF-8 sequence at s[i], or 0 if it is not one
/// (a stray continuation byte, an overlong form, a surrogate, past U+10FFFF).
std::size_t utf8_length(std::string_view s, std::size_t i, std::uint32_t& code_point) {
    const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(s[k]); };
    const unsigned char lead = byte(i);
    std::size_t n = 0;
    std::uint32_t min = 0;
    if (lead >= 0xC2 && lead <= 0xDF) n = 2, min = 0x80, code_point = lead & 0x1Fu;
    else if (lead >= 0xE0 && lead <= 0xEF) n = 3, min = 0x800, code_point = lead & 0x0Fu;
    else if (lead >= 0xF0 && lead <= 0xF4) n = 4, min = 0x10000, code_point = lead & 0x07u;
    else return 0;
    if (i + n > s.size()) return 0;
    for (std::size_t k = 1; k != n; ++k) {
        if ((byte(i + k) & 0xC0) != 0x80) return 0;
        code_point = (code_point << 6) | (byte(i + k) & 0x3Fu);
    }
    if (code_point < min || code_point > 0x10FFFF || (code_point >= 0xD800 && code_point <= 0xDFFF)) return 0;
    return n;
}

/// The Unicode controls of text direction, which g++ warns about
/// (-Wbidi-chars) in comments and string literals alike.
bool is_bidi_control(std::uint32_t cp) {
    return cp == 0x061C || cp == 0x200E || cp == 0x200F || (cp >= 0x202A && cp <= 0x202E) ||
           (cp >= 0x2066 && cp <= 0x2069);
}

void append_octal(std::string& out, unsigned char c) {
    out += '\\';
    out += static_cast<char>('0' + ((c >> 6) & 7));
    out += static_cast<char>('0' + ((c >> 3) & 7));
    out += static_cast<char>('0' + (c & 7));
}

/// `s` as a C++ string literal with the same bytes: quotes, backslashes and
/// control characters escaped, '?' too (no trigraph), valid UTF-8 as it is
/// except the direction controls, and bytes that are not UTF-8 as octal
/// escapes (the compilers warn about them written raw).
std::string cpp_string(std::string_view s) {
    std::string out = "\"";
    for (std::size_t i = 0; i < s.size();) {
        const auto c = static_cast<unsigned char>(s[i]);
        if (c >= 0x80) {
            std::uint32_t cp = 0;
            const std::size_t n = utf8_length(s, i, cp);
            if (n == 0 || is_bidi_control(cp)) {
                for (std::size_t k = 0; k != (n == 0 ? 1 : n); ++k) append_octal(out, static_cast<unsigned char>(s[i + k]));
                i += n == 0 ? 1 : n;
            } else {
                out.append(s.substr(i, n));
                i += n;
            }
            continue;
        }
        ++i;
        if (c == '"' || c == '\\') {
            out += '\\';
            out += static_cast<char>(c);
        } else if (c == '\n') {
            out += "\\n";
        } else if (c == '\t') {
            out += "\\t";
        } else if (c == '\r') {
            out += "\\r";
        } else if (c < 0x20 || c == 0x7f) {
            append_octal(out, c);
        } else if (c == '?') {
            out += "\\?";  // no trigraphs
        } else {
            out += static_cast<char>(c);
        }
    }
    return out + "\"";
}

/// `s` as a std::string_view: the literal alone converts to one, but stops
/// at a NUL, so text holding one gives its length.
std::string string_view_literal(std::string_view s) {
    if (s.find('\0') == std::string_view::npos) return cpp_string(s);
    return "std::string_view{" + cpp_string(s) + ", " + std::to_string(s.size()) + "}";
}

/// One line of free text (no line breaks in it) as it can stand in a `//`
/// comment: control characters become spaces, a direction control or a byte
/// that is not UTF-8 is named (<U+202E>, <0xFF>), a trigraph is broken
/// (?\?/), and a line that would end in a backslash, which would continue
/// the comment onto the next line, is quoted.
std::string comment_text(std::string_view s) {
    std::string out;
    for (std::size_t i = 0; i < s.size();) {
        const auto c = static_cast<unsigned char>(s[i]);
        if (c >= 0x80) {
            std::uint32_t cp = 0;
            const std::size_t n = utf8_length(s, i, cp);
            char name[16];
            if (n == 0) {
                std::snprintf(name, sizeof name, "<0x%02X>", static_cast<unsigned>(c));
                out += name;
                ++i;
            } else if (is_bidi_control(cp)) {
                std::snprintf(name, sizeof name, "<U+%04X>", static_cast<unsigned>(cp));
                out += name;
                i += n;
            } else {
                out.append(s.substr(i, n));
                i += n;
            }
            continue;
        }
        ++i;
        if (c < 0x20 || c == 0x7f) out += ' ';
        else if (c == '?' && !out.empty() && out.back() == '?' && i < s.size() &&
                 std::string_view("=/'()!<>-").find(s[i]) != std::string_view::npos)
            out += "\\?";
        else out += static_cast<char>(c);
    }
    while (!out.empty() && out.back() == ' ') out.pop_back();
    if (!out.empty() && out.back() == '\\') out = "\"" + out + "\"";
    return out;
}

/// Free text of several lines (a description) as `///` comment lines: one
/// per line of the text, whatever ends it (\n, \r\n or a lone \r), without
/// the empty lines at its start and end.
std::string comment_lines(std::string_view text) {
    std::vector<std::string> lines;
    std::size_t begin = 0;
    while (begin <= text.size()) {
        std::size_t end = text.find_first_of("\r\n", begin);
        if (end == std::string_view::npos) end = text.size();
        lines.push_back(comment_text(text.substr(begin, end - begin)));
        begin = end + (text.compare(end, 2, "\r\n") == 0 ? 2 : 1);
    }
    while (!lines.empty() && lines.back().empty()) lines.pop_back();
    std::size_t first = 0;
    while (first < lines.size() && lines[first].empty()) ++first;
    std::string out;
    for (std::size_t i = first; i < lines.size(); ++i) out += lines[i].empty() ? "///\n" : "/// " + lines[i] + "\n";
    return out;
}

std::string float_literal(double v) {
    char buf[64];
    auto r = std::to_chars(buf, buf + sizeof buf, v);
    std::string s(buf, r.ptr);
    if (s.find_first_of(".e") == std::string::npos) s += ".0";
    return s;
}

std::string int_literal(std::int64_t v) {
    if (v == INT64_MIN) return "(-9223372036854775807 - 1)";
    return std::to_string(v);
}

class header_writer {
public:
    header_writer(const config& cfg, const emit_options& o) : cfg_(cfg), o_(o), ns_("::" + o.namespace_name) {}

    std::string run() {
        std::string names;
        for (std::size_t i = 0; i != o_.config_names.size(); ++i)
            names += (i ? (i + 1 == o_.config_names.size() ? " and " : ", ") : "") + comment_text(o_.config_names[i]);
        out_ += "// Generated by borg-gen from " + names + ". Do not edit: change " + names + " and build again.\n";
        out_ += "#pragma once\n\n#include <borg/generated.hpp>\n\n";
        enumerations();
        memory();
        params();
        behaviors();
        catalog();
        return out_;
    }

private:
    const config& cfg_;
    const emit_options& o_;
    std::string ns_;
    std::string out_;

    void open_ns() { out_ += "namespace " + o_.namespace_name + " {\n\n"; }
    void close_ns() { out_ += "}  // namespace " + o_.namespace_name + "\n\n"; }

    std::string cpp_type(const value_type& t) const {
        switch (t.base) {
            case base_type::boolean: return "bool";
            case base_type::integer: return "std::int64_t";
            case base_type::floating: return "double";
            case base_type::string: return "borg::string<" + std::to_string(t.capacity) + ">";
            case base_type::enumeration: return ns_ + "::" + cfg_.enumerations[static_cast<std::size_t>(t.enumeration)].name;
        }
        return "void";
    }

    std::string constant_value(const constant& c) const {
        switch (c.type.base) {
            case base_type::boolean: return c.bool_value ? "true" : "false";
            case base_type::integer: return int_literal(c.int_value);
            case base_type::floating: return float_literal(c.float_value);
            case base_type::string: return cpp_string(c.string_value);
            case base_type::enumeration:
                return cpp_type(c.type) + "::" +
                       cfg_.enumerations[static_cast<std::size_t>(c.type.enumeration)].cpp_members[static_cast<std::size_t>(c.enum_member)];
        }
        return "{}";
    }

    void enumerations() {
        open_ns();
        for (auto& e : cfg_.enumerations) {
            out_ += "/// [types] " + e.name + "\nenum class " + e.name + " : std::uint8_t {";
            for (std::size_t i = 0; i != e.cpp_members.size(); ++i) out_ += (i ? ", " : " ") + e.cpp_members[i];
            out_ += " };\n\n";
        }
        out_ += "/// The enumerations, for reflection.\nusing enumeration_list = borg::type_list<";
        for (std::size_t i = 0; i != cfg_.enumerations.size(); ++i)
            out_ += (i ? ", " : "") + ns_ + "::" + cfg_.enumerations[i].name;
        out_ += ">;\n\n";
        close_ns();
        if (cfg_.enumerations.empty()) return;
        out_ += "namespace borg {\n\n";
        for (auto& e : cfg_.enumerations) {
            out_ += "template <>\nstruct enumeration_traits<" + ns_ + "::" + e.name + "> {\n";
            out_ += "    static constexpr std::string_view name = " + cpp_string(e.name) + ";\n";
            out_ += "    static constexpr std::array<std::string_view, " + std::to_string(e.members.size()) + "> names{";
            for (std::size_t i = 0; i != e.members.size(); ++i) out_ += (i ? ", " : "") + string_view_literal(e.members[i]);
            out_ += "};\n};\n\n";
        }
        out_ += "}  // namespace borg\n\n";
    }

    void memory() {
        open_ns();
        out_ += "/// [memory]: one declaration per key.\nnamespace keys {\n\n";
        for (std::size_t i = 0; i != cfg_.memory.size(); ++i) {
            auto& k = cfg_.memory[i];
            out_ += "struct " + k.cpp_name + " {\n";
            out_ += "    static constexpr std::string_view name = " + cpp_string(k.name) + ";\n";
            out_ += "    using type = " + cpp_type(k.type) + ";" + (k.type.extent ? "  // of each element" : "") + "\n";
            if (k.type.extent) out_ += "    static constexpr std::size_t extent = " + std::to_string(k.type.extent) + ";\n";
            out_ += "    static constexpr double freshness = " + float_literal(k.freshness) + ";  // seconds\n";
            out_ += "    static constexpr std::size_t index = " + std::to_string(i) + ";\n};\n\n";
        }
        out_ += "}  // namespace keys\n\n";
        out_ += "/// What memory holds: every key of [memory].\nstruct memory_schema {\n    using keys = borg::type_list<";
        for (std::size_t i = 0; i != cfg_.memory.size(); ++i)
            out_ += (i ? ", " : "") + ns_ + "::keys::" + cfg_.memory[i].cpp_name;
        out_ += ">;\n    static constexpr double default_freshness = " + float_literal(cfg_.default_freshness) + ";\n};\n\n";
        out_ += "/// The memory keys as conditions: mem::cup_holding == true\nnamespace mem {\n\n";
        for (auto& k : cfg_.memory)
            out_ += "inline constexpr borg::expr::memory_key<" + ns_ + "::keys::" + k.cpp_name + "> " + k.cpp_name + "{};\n";
        out_ += "\n}  // namespace mem\n\n";
        children();
    }

    /// The children of each implementation that declares some, as values:
    /// children::<implementation>::<child> is borg::child<"<child>">.
    void children() {
        bool any = false;
        for (auto& b : cfg_.behaviors)
            for (auto& i : b.implementations) any = any || !i.children.empty();
        if (!any) return;
        out_ += "/// The children of the implementations: ctx.child(children::<implementation>::<child>),\n"
                "/// and in conditions children::<implementation>::<child>.finished().\nnamespace children {\n\n";
        for (auto& b : cfg_.behaviors)
            for (auto& i : b.implementations) {
                if (i.children.empty()) continue;
                out_ += "namespace " + i.name + " {\n";
                for (auto& c : i.children)
                    out_ += "inline constexpr borg::expr::child_ref<" + cpp_string(c.name) + "> " + c.name + "{};\n";
                out_ += "}  // namespace " + i.name + "\n\n";
            }
        out_ += "}  // namespace children\n\n";
    }

    void params() {
        out_ += "// Parameters of the behaviors: aggregates, so ab.goto_location({.location = ...}) works.\n\n";
        for (auto& b : cfg_.behaviors) {
            out_ += "struct " + b.name + "_params {\n";
            for (auto& p : b.params) {
                out_ += "    " + cpp_type(p.type) + " " + p.name + "{" +
                        (p.default_value ? constant_value(*p.default_value) : std::string{}) + "};\n";
            }
            out_ += "};\n\n";
        }
        out_ += "// The implementations: C++ types you write, one per name in behaviors.config.\n\n";
        for (auto& b : cfg_.behaviors)
            for (auto& i : b.implementations) out_ += "struct " + i.name + ";  // implements " + b.name + "\n";
        out_ += "\n// The behaviors, defined below (each implementation's declaration names its behavior).\n\n";
        for (auto& b : cfg_.behaviors) out_ += "struct " + b.name + ";\n";
        out_ += "\n/// Every behavior of " + comment_text(o_.config_names.front()) +
                (o_.config_names.size() > 1 ? " and the others" : "") +
                ", in file order: each behavior names it (config_behaviors), and the\n"
                "/// executive finds a graph's behaviors among them.\nusing behavior_list = borg::type_list<";
        for (std::size_t i = 0; i != cfg_.behaviors.size(); ++i) out_ += (i ? ", " : "") + ns_ + "::" + cfg_.behaviors[i].name;
        out_ += ">;\n\n";
    }

    std::string expression(const condition& c, const behavior& owner, int index) const {
        const ast_node& n = c.tree.nodes[static_cast<std::size_t>(index)];
        const auto ui = static_cast<std::size_t>(index);
        switch (n.kind) {
            case node_kind::bool_literal: return n.bool_value ? "borg::lit(true)" : "borg::lit(false)";
            case node_kind::int_literal: return "borg::lit(std::int64_t{" + int_literal(n.int_value) + "})";
            case node_kind::float_literal: return "borg::lit(" + float_literal(n.float_value) + ")";
            case node_kind::string_literal:
                if (c.node_types[ui].base == base_type::enumeration)
                    return "borg::lit(" + cpp_type(c.node_types[ui]) + "::" +
                           cfg_.enumerations[static_cast<std::size_t>(c.node_types[ui].enumeration)].cpp_members[static_cast<std::size_t>(c.node_refs[ui])] + ")";
                return "borg::lit(std::string_view{" + cpp_string(n.text) +
                       (n.text.find('\0') == std::string::npos ? "" : ", " + std::to_string(n.text.size())) + "})";
            case node_kind::path:
                if (c.node_ref_kind[ui] == 0) return ns_ + "::mem::" + cfg_.memory[static_cast<std::size_t>(c.node_refs[ui])].cpp_name;
                {
                    const auto& p = owner.params[static_cast<std::size_t>(c.node_refs[ui])];
                    return "borg::param<" + cpp_string(p.name) + ", &" + ns_ + "::" + owner.name + "_params::" + p.name + ">";
                }
            case node_kind::child_status:
                return "borg::child<" + cpp_string(n.segments.at(0)) + ">." + n.text + "()";
            case node_kind::memory_query: return "borg::" + n.text + "(" + expression(c, owner, n.lhs) + ")";
            case node_kind::index: {
                const ast_node& i = c.tree.nodes[static_cast<std::size_t>(n.rhs)];
                std::string at;
                if (i.kind == node_kind::int_literal) at = "borg::index<" + int_literal(i.int_value) + ">";
                else at = expression(c, owner, n.rhs);
                return ns_ + "::mem::" + cfg_.memory[static_cast<std::size_t>(c.node_refs[ui])].cpp_name + "[" + at + "]";
            }
            case node_kind::unary:
                return std::string(n.oper == op::logical_not ? "!" : "-") + "(" + expression(c, owner, n.lhs) + ")";
            case node_kind::binary: {
                std::string sym = op_symbol(n.oper);
                if (n.oper == op::logical_and) sym = "&&";
                if (n.oper == op::logical_or) sym = "||";
                return "(" + expression(c, owner, n.lhs) + " " + sym + " " + expression(c, owner, n.rhs) + ")";
            }
        }
        return "";
    }

    std::string where(const condition& c) const {
        const position p = c.at(0);
        const std::string& file = o_.config_names.at(p.file < o_.config_names.size() ? p.file : 0);
        return file + ":" + std::to_string(p.line) + ":" + std::to_string(p.column);
    }

    std::string named(const condition& c, const behavior& owner, const std::string& indent) const {
        return "borg::named_condition{" + string_view_literal(c.text) + ",\n" + indent + "    " +
               expression(c, owner, c.tree.root) + ",\n" + indent + "    " + cpp_string(where(c)) + "}";
    }

    static std::string selector_enum(const std::string& s) { return "borg::selector_kind::" + s; }

    void behaviors() {
        for (std::size_t bi : children_first_order(cfg_)) {
            const behavior& b = cfg_.behaviors[bi];
            for (auto& impl : b.implementations) {
                out_ += "/// Implementation '" + impl.name + "' of behavior '" + b.name + "'.\n";
                out_ += "struct " + impl.name + "_declaration {\n";
                out_ += "    static constexpr std::string_view name = " + cpp_string(impl.name) + ";\n";
                out_ += "    static constexpr std::string_view description = " + string_view_literal(impl.description) + ";\n";
                out_ += "    using type = " + ns_ + "::" + impl.name + ";\n";
                out_ += "    using behavior = " + ns_ + "::" + b.name + ";\n";
                out_ += "    static constexpr bool children_declared = " + std::string(impl.children_declared ? "true" : "false") + ";\n";
                out_ += "    static constexpr auto children = borg::declarations(";
                for (std::size_t ci = 0; ci != impl.children.size(); ++ci) {
                    const child& c = impl.children[ci];
                    const behavior& cb = cfg_.behaviors[static_cast<std::size_t>(c.behavior_index)];
                    out_ += std::string(ci ? "," : "") + "\n        borg::declare_child<" + ns_ + "::" + cb.name + ">(\n";
                    out_ += "            " + cpp_string(c.name) + ",\n            " + ns_ + "::" + cb.name + "_params{";
                    for (std::size_t pi = 0; pi != c.params.size(); ++pi)
                        out_ += (pi ? ", ." : ".") + c.params[pi].first + " = " + constant_value(c.params[pi].second);
                    out_ += "},\n            " + named(c.precondition, b, "            ") + ",\n            " +
                            (c.stop_on_exception ? "true" : "false") + ")";
                }
                out_ += ");\n};\n\n";
            }
            out_ += comment_lines(b.description);
            out_ += "struct " + b.name + " {\n";
            out_ += "    static constexpr std::string_view name = " + cpp_string(b.name) + ";\n";
            out_ += "    static constexpr std::string_view description = " + string_view_literal(b.description) + ";\n";
            out_ += "    using params_type = " + ns_ + "::" + b.name + "_params;\n";
            out_ += "    using memory_schema = " + ns_ + "::memory_schema;\n";
            out_ += "    using config_behaviors = " + ns_ + "::behavior_list;\n";
            out_ += "    /// The parameters as conditions: self.<parameter>.\n    struct self {\n";
            for (auto& p : b.params)
                out_ += "        static constexpr auto " + p.name + " = borg::param<" + cpp_string(p.name) + ", &" + ns_ +
                        "::" + b.name + "_params::" + p.name + ">;\n";
            out_ += "    };\n";
            out_ += "    static constexpr auto postcondition = " + named(b.postcondition, b, "    ") + ";\n";
            out_ += "    static constexpr auto exceptions = borg::declarations(";
            for (std::size_t ei = 0; ei != b.exceptions.size(); ++ei)
                out_ += std::string(ei ? "," : "") + "\n        " + named(b.exceptions[ei], b, "        ");
            out_ += ");\n";
            out_ += "    static constexpr double timeout = " + (b.timeout ? float_literal(*b.timeout) : std::string("borg::no_timeout")) + ";  // seconds\n";
            out_ += "    static constexpr borg::selector_kind selector = " + selector_enum(b.selector) + ";\n";
            out_ += "    static constexpr borg::reward_kind reward = borg::reward_kind::" + b.reward + ";\n";
            out_ += "    static constexpr unsigned retry_next = " + std::to_string(b.retry_next) + ";\n";
            out_ += "    using implementations = borg::type_list<";
            for (std::size_t ii = 0; ii != b.implementations.size(); ++ii)
                out_ += (ii ? ", " : "") + ns_ + "::" + b.implementations[ii].name + "_declaration";
            out_ += ">;\n};\n\n";
        }
    }

    void catalog() {
        out_ += "/// The behavior catalog (the seed's AllBehaviors): ab.<behavior>(params).\nstruct all_behaviors {\n";
        for (auto& b : cfg_.behaviors) {
            out_ += "    constexpr borg::behavior_spec<" + ns_ + "::" + b.name + "> " + b.name + "(" + ns_ + "::" + b.name +
                    "_params params = {}) const noexcept { return {params}; }\n";
        }
        out_ += "};\n\ninline constexpr all_behaviors ab{};\n\n";
        close_ns();
    }
};

}  // namespace

std::string emit_header(const config& cfg, const emit_options& options) { return header_writer(cfg, options).run(); }

}  // namespace borg::gen
