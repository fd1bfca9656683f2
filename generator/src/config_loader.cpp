#include "config_loader.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <map>
#include <set>

#define TOML_HEADER_ONLY 1
#define TOML_ENABLE_FORMATTERS 0
// toml++ (3.3, 3.4) states the preconditions of its parser functions as
// TOML_ASSERT_ASSUME: assert() without NDEBUG, __builtin_assume() with it.
// A malformed table header such as [(x], [[[a]]] or [[= breaks one of them
// (parse_key's first character; fixed upstream in marzer/tomlplusplus#301):
// borg-gen aborted in debug builds and had undefined behavior in release
// builds. Checked as nothing, the parser goes on to its own error for that
// character, a normal parse_error. The plain TOML_ASSERTs stay.
#include <toml++/impl/preprocessor.h>
#undef TOML_ASSERT_ASSUME
#define TOML_ASSERT_ASSUME(expr) static_cast<void>(0)
#include <toml++/toml.h>

#include "names.hpp"

namespace borg::gen {

std::string type_name(const config& cfg, const value_type& t) {
    switch (t.base) {
        case base_type::boolean: return "bool";
        case base_type::integer: return "int";
        case base_type::floating: return "float";
        case base_type::string: return "string";
        case base_type::enumeration:
            return t.enumeration >= 0 && static_cast<std::size_t>(t.enumeration) < cfg.enumerations.size()
                       ? "enumeration '" + cfg.enumerations[static_cast<std::size_t>(t.enumeration)].name + "'"
                       : "enumeration";
    }
    return "?";
}

namespace {

position pos_of(const toml::source_region& r) { return {r.begin.line, r.begin.column}; }
position pos_of(const toml::node& n) { return pos_of(n.source()); }
position pos_of(const toml::key& k) { return pos_of(k.source()); }

bool is_continuation(char c) { return (static_cast<unsigned char>(c) & 0xC0) == 0x80; }

/// Appends UTF-8 of code point cp.
void append_utf8(std::string& out, std::uint32_t cp) {
    if (cp < 0x80) {
        out += static_cast<char>(cp);
    } else if (cp < 0x800) {
        out += static_cast<char>(0xC0 | (cp >> 6));
        out += static_cast<char>(0x80 | (cp & 0x3F));
    } else if (cp < 0x10000) {
        out += static_cast<char>(0xE0 | (cp >> 12));
        out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
        out += static_cast<char>(0x80 | (cp & 0x3F));
    } else {
        out += static_cast<char>(0xF0 | (cp >> 18));
        out += static_cast<char>(0x80 | ((cp >> 12) & 0x3F));
        out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
        out += static_cast<char>(0x80 | (cp & 0x3F));
    }
}

/// The source position of every byte of a TOML string's value, read again
/// from the source so that escapes and multi-line strings map correctly.
/// Falls back to the string's own position if the text does not match.
std::vector<position> map_string(const source_file& src, const toml::node& node, const std::string& value) {
    const std::string& t = src.text();
    const position start = pos_of(node);
    std::size_t i = src.offset_of(start);
    std::vector<position> out;
    std::string decoded;
    auto fallback = [&] {
        std::vector<position> all(value.size() + 1, start);
        return all;
    };
    if (i >= t.size()) return fallback();
    const bool literal = t[i] == '\'';
    if (t[i] != '\'' && t[i] != '"') return fallback();
    const char q = t[i];
    const bool multi = t.compare(i, 3, std::string(3, q)) == 0;
    i += multi ? 3 : 1;
    if (multi) {
        if (i < t.size() && t[i] == '\n') ++i;
        else if (i + 1 < t.size() && t[i] == '\r' && t[i + 1] == '\n') i += 2;
    }
    // The positions of increasing offsets, walked from the string's start:
    // src.position_of() counts columns from the start of the line, so one
    // call per byte took quadratic time on a long line (a 360 kB condition on
    // one line: a minute).
    std::size_t walked = i;
    position here = src.position_of(i);
    auto position_at = [&](std::size_t at) {
        if (at < walked) return src.position_of(at);
        for (; walked < at && walked < t.size(); ++walked) {
            if (t[walked] == '\n') here = {here.line + 1, 1};
            else if (!is_continuation(t[walked])) ++here.column;
        }
        return here;
    };
    auto push = [&](std::size_t at, const std::string& bytes) {
        const position p = position_at(at);
        for (std::size_t k = 0; k != bytes.size(); ++k) out.push_back(p);
        decoded += bytes;
    };
    while (i < t.size()) {
        if (t[i] == q) {
            if (!multi) break;
            std::size_t run = 0;
            while (i + run < t.size() && t[i + run] == q) ++run;
            if (run >= 3) {  // the closing delimiter; up to two quotes before it are content
                for (std::size_t k = 0; k + 3 < run && k < 2; ++k) push(i + k, std::string(1, q));
                i += run - 3;
                break;
            }
        }
        const std::size_t at = i;
        if (!literal && t[i] == '\\') {
            if (i + 1 >= t.size()) return fallback();
            const char e = t[i + 1];
            std::string bytes;
            switch (e) {
                case 'b': bytes = "\b"; i += 2; break;
                case 't': bytes = "\t"; i += 2; break;
                case 'n': bytes = "\n"; i += 2; break;
                case 'f': bytes = "\f"; i += 2; break;
                case 'r': bytes = "\r"; i += 2; break;
                case 'e': bytes = "\x1b"; i += 2; break;
                case '"': bytes = "\""; i += 2; break;
                case '\\': bytes = "\\"; i += 2; break;
                case 'u':
                case 'U': {
                    const std::size_t n = e == 'u' ? 4 : 8;
                    if (i + 2 + n > t.size()) return fallback();
                    std::uint32_t cp = 0;
                    for (std::size_t k = 0; k != n; ++k) {
                        const char h = t[i + 2 + k];
                        cp = cp * 16 + static_cast<std::uint32_t>(std::isdigit(static_cast<unsigned char>(h)) ? h - '0' : (std::tolower(static_cast<unsigned char>(h)) - 'a' + 10));
                    }
                    append_utf8(bytes, cp);
                    i += 2 + n;
                    break;
                }
                default:
                    if (multi) {  // line-ending backslash: skip whitespace and newlines
                        i += 1;
                        while (i < t.size() && (t[i] == ' ' || t[i] == '\t' || t[i] == '\n' || t[i] == '\r')) ++i;
                        continue;
                    }
                    return fallback();
            }
            push(at, bytes);
            continue;
        }
        std::size_t len = 1;
        while (i + len < t.size() && is_continuation(t[i + len])) ++len;
        if (multi && t[i] == '\r' && i + 1 < t.size() && t[i + 1] == '\n') {
            ++i;  // CRLF in a multi-line string is a newline
            continue;
        }
        push(at, t.substr(i, len));
        i += len;
    }
    if (decoded != value) return fallback();
    out.push_back(position_at(i));
    return out;
}

/// toml++ limits the nesting of arrays and inline tables (TOML_MAX_NESTED_VALUES)
/// but not that of dotted keys and table headers: each part of [a.a.a] or of
/// a.a.a = 1 is one more table, and toml++ destroys its tables recursively,
/// so a key of some 100000 parts overflowed the stack (even when parsing
/// failed). A statement -- a table header, or a key and its value up to the
/// newline outside brackets -- may therefore have at most max_statement_dots
/// '.' outside strings and comments, which bounds the depth of the tree.
/// Returns the offset of the first '.' too many, or npos.
constexpr std::size_t max_statement_dots = 1000;

std::size_t too_deeply_dotted(const std::string& t) {
    std::size_t dots = 0, brackets = 0;
    for (std::size_t i = 0; i < t.size(); ++i) {
        const char c = t[i];
        if (c == '#') {  // a comment, to the end of the line
            while (i + 1 < t.size() && t[i + 1] != '\n') ++i;
        } else if (c == '"' || c == '\'') {
            const bool multi = t.compare(i, 3, std::string(3, c)) == 0;
            for (i += multi ? 3 : 1; i < t.size(); ++i) {
                if (c == '"' && t[i] == '\\') {
                    ++i;  // an escape: the next byte is content
                } else if (!multi && t[i] == '\n') {
                    --i;  // unterminated (toml++ reports it): the newline ends the statement
                    break;
                } else if (t[i] == c && (!multi || t.compare(i, 3, std::string(3, c)) == 0)) {
                    while (multi && i + 1 < t.size() && t[i + 1] == c) ++i;  // """"" ends with content quotes
                    break;
                }
            }
        } else if (c == '[' || c == '{') {
            ++brackets;
        } else if ((c == ']' || c == '}') && brackets > 0) {
            --brackets;
        } else if (c == '\n' && brackets == 0) {
            dots = 0;
        } else if (c == '.' && ++dots > max_statement_dots) {
            return i;
        }
    }
    return std::string::npos;
}

class loader {
public:
    loader(const source_file& src, config& cfg, diagnostics& diag) : src_(src), cfg_(cfg), diag_(diag) {}

    void load() {
        if (const std::size_t at = too_deeply_dotted(src_.text()); at != std::string::npos) {
            diag_.error(src_.position_of(at), "TOML nesting: more than " + std::to_string(max_statement_dots) +
                                                  " '.' outside strings in one statement; keys and tables "
                                                  "dotted this deeply are not supported");
            return;
        }
        toml::table root;
        try {
            root = toml::parse(src_.text(), src_.name());
        } catch (const toml::parse_error& e) {
            const position where = pos_of(e.source());
            diag_.error(where, "TOML syntax: " + explained(std::string(e.description()), where));
            return;
        }
        // Reserved tables first: the behaviors' types refer to them.
        if (auto* b = root.get("borg")) load_borg(*b);
        if (auto* t = root.get("types")) load_types(*t);
        if (auto* m = root.get("memory")) load_memory_table(*m);
        std::vector<std::pair<const toml::key*, toml::node*>> behaviors;
        for (auto&& [k, v] : root) {
            if (k.str() == "borg" || k.str() == "types" || k.str() == "memory") continue;
            behaviors.emplace_back(&k, &v);
        }
        std::sort(behaviors.begin(), behaviors.end(), [](const auto& a, const auto& b) {
            const auto pa = pos_of(*a.first), pb = pos_of(*b.first);
            return pa.line != pb.line ? pa.line < pb.line : pa.column < pb.column;
        });
        for (auto& [k, v] : behaviors) load_behavior(*k, *v);
    }

private:
    const source_file& src_;
    config& cfg_;
    diagnostics& diag_;

    void error(position p, std::string m) { diag_.error(p, std::move(m)); }

    /// toml++'s description of a syntax error, with what it usually means here.
    std::string explained(const std::string& d, position where) const {
        const std::string_view line = src_.line_text(where.line);
        const std::size_t at = src_.offset_of(where) - src_.offset_of({where.line, 1});
        const bool at_line_end = at >= line.size();
        if (d.find("unescaped control characters") != std::string::npos && at_line_end)
            return "unterminated string: the closing quote is missing (a \"...\" string ends on its line; "
                   "use \"\"\"...\"\"\" for text on several lines)";
        if (d.find("parsing string") != std::string::npos && d.find("end-of-file") != std::string::npos)
            return "unterminated string: the closing quote is missing at the end of the file";
        if (d.find("inline table") != std::string::npos && at_line_end)
            return d + " (an inline table { ... } must be written on one line)";
        if (d.find("could not determine value type") != std::string::npos ||
            d.find("Error while parsing boolean") != std::string::npos) {
            // The key of the value: the name before the last '=' ahead of the error.
            std::string_view key = line.substr(0, std::min(at, line.size()));
            key = key.substr(0, key.rfind('=') == std::string_view::npos ? 0 : key.rfind('='));
            while (!key.empty() && (key.back() == ' ' || key.back() == '\t')) key.remove_suffix(1);
            std::size_t start = key.size();
            while (start > 0 && (std::isalnum(static_cast<unsigned char>(key[start - 1])) || key[start - 1] == '_')) --start;
            key = key.substr(start);
            if (at < line.size() && line[at] == '=') return d + " (one '=' goes between a key and its value)";
            if (key == "exceptions")
                return d + " (conditions are quoted strings, e.g. exceptions = [\"m.isnow(robot.stalled == true)\"])";
            if (key == "postcondition" || key == "exception" || key == "precondition")
                return d + " (a condition is a quoted string, e.g. " + std::string(key) + " = \"m.isnow(cup.holding == true)\")";
            if (d.find("Error while parsing boolean") != std::string::npos)
                return d + " (TOML's booleans are true and false, in lower case)";
            return d + " (text must be quoted: \"...\")";
        }
        return d;
    }

    static std::vector<std::string> keys_of(std::initializer_list<const char*> l) {
        return {l.begin(), l.end()};
    }

    /// Reports keys of `t` that are not in `allowed`.
    void check_keys(const toml::table& t, const std::vector<std::string>& allowed, const std::string& where) {
        for (auto&& [k, v] : t) {
            if (std::find(allowed.begin(), allowed.end(), std::string(k.str())) == allowed.end()) {
                std::string hint = did_you_mean(k.str(), allowed);
                if (k.str() == "precondition" && !hint.empty())
                    hint += " (a precondition belongs to a child: children = [ { name = \"...\", behavior = "
                            "\"...\", precondition = \"...\" } ])";
                error(pos_of(k), "unknown key '" + std::string(k.str()) + "' in " + where + hint);
            }
        }
    }

    void reserved_as_behavior(const toml::table& t, const char* name, const char* meaning) {
        for (const char* k : {"postcondition", "exception", "exceptions", "implementations", "params", "timeout"}) {
            if (auto* n = t.get(k)) {
                error(pos_of(*n), std::string("'") + name + "' is a reserved table (" + meaning +
                                      "); a behavior cannot be named '" + name + "'");
                return;
            }
        }
    }

    // ------------------------------------------------------------ [borg]
    void load_borg(toml::node& n) {
        auto* t = n.as_table();
        if (!t) return error(pos_of(n), "'borg' must be a table of options: [borg]");
        reserved_as_behavior(*t, "borg", "options of the generator");
        check_keys(*t, keys_of({"string_capacity", "postcondition", "exception", "exceptions", "implementations", "params", "timeout"}), "[borg] (the options are: string_capacity)");
        if (auto* c = t->get("string_capacity")) {
            auto* i = c->as_integer();
            if (!i || i->get() < 1 || i->get() > 4096)
                error(pos_of(*c), "string_capacity must be an integer from 1 to 4096");
            else
                cfg_.string_capacity = static_cast<std::size_t>(i->get());
        }
    }

    // ------------------------------------------------------------ [types]
    void load_types(toml::node& n) {
        auto* t = n.as_table();
        if (!t) return error(pos_of(n), "'types' must be a table of enumerations: [types]");
        reserved_as_behavior(*t, "types", "the enumerations");
        std::vector<std::pair<const toml::key*, toml::node*>> entries;
        for (auto&& [k, v] : *t) entries.emplace_back(&k, &v);
        std::sort(entries.begin(), entries.end(), [](const auto& a, const auto& b) {
            return pos_of(*a.first).line < pos_of(*b.first).line;
        });
        for (auto& [kp, vp] : entries) {
            const std::string name(kp->str());
            if (name == "postcondition" || name == "exception" || name == "exceptions" || name == "implementations" || name == "params" || name == "timeout") continue;
            const position where = pos_of(*kp);
            if (const std::string p = identifier_problem(name); !p.empty()) {
                error(where, "enumeration name '" + name + "' is " + p);
                continue;
            }
            if (name == "bool" || name == "int" || name == "float" || name == "string") {
                error(where, "'" + name + "' is a built-in type and cannot be redefined as an enumeration");
                continue;
            }
            auto* arr = vp->as_array();
            if (!arr) {
                error(pos_of(*vp), "enumeration '" + name + "' must be a list of member names, e.g. " + name +
                                       " = [\"a\", \"b\"]");
                continue;
            }
            enumeration e;
            e.name = name;
            e.where = where;
            if (arr->empty()) error(pos_of(*vp), "enumeration '" + name + "' has no members");
            if (arr->size() > 255) error(pos_of(*vp), "enumeration '" + name + "' has more than 255 members");
            for (auto& m : *arr) {
                auto* s = m.as_string();
                if (!s) {
                    error(pos_of(m), "members of enumeration '" + name + "' must be strings");
                    continue;
                }
                const std::string member = s->get();
                const std::string cpp = cpp_member_name(member);
                if (member.empty()) {
                    error(pos_of(m), "empty member name in enumeration '" + name + "'");
                    continue;
                }
                if (std::find(e.members.begin(), e.members.end(), member) != e.members.end()) {
                    error(pos_of(m), "duplicate member '" + member + "' in enumeration '" + name + "'");
                    continue;
                }
                if (auto it = std::find(e.cpp_members.begin(), e.cpp_members.end(), cpp); it != e.cpp_members.end()) {
                    error(pos_of(m), "members '" + e.members[static_cast<std::size_t>(it - e.cpp_members.begin())] +
                                         "' and '" + member + "' of enumeration '" + name +
                                         "' both become the C++ name '" + cpp + "'");
                    continue;
                }
                e.members.push_back(member);
                e.cpp_members.push_back(cpp);
            }
            cfg_.enumerations.push_back(std::move(e));
        }
    }

    std::vector<std::string> type_names() const {
        std::vector<std::string> names{"bool", "int", "float", "string"};
        for (auto& e : cfg_.enumerations) names.push_back(e.name);
        return names;
    }

    /// Parses a type name; reports an unknown one at `where`.
    std::optional<value_type> parse_type(const std::string& name, position where) {
        value_type t;
        if (name == "bool") t.base = base_type::boolean;
        else if (name == "int") t.base = base_type::integer;
        else if (name == "float") t.base = base_type::floating;
        else if (name == "string") {
            t.base = base_type::string;
            t.capacity = cfg_.string_capacity;
        } else {
            for (std::size_t i = 0; i != cfg_.enumerations.size(); ++i)
                if (cfg_.enumerations[i].name == name) {
                    t.base = base_type::enumeration;
                    t.enumeration = static_cast<int>(i);
                    return t;
                }
            std::string hint = did_you_mean(name, type_names());
            static const std::map<std::string, std::string> other_languages{
                {"boolean", "bool"}, {"integer", "int"}, {"int64", "int"},   {"long", "int"},
                {"double", "float"}, {"number", "float"}, {"real", "float"}, {"str", "string"},
                {"text", "string"}};
            if (auto it = other_languages.find(name); it != other_languages.end())
                hint = "; did you mean '" + it->second + "'?";
            error(where, "unknown type '" + name + "'" + hint +
                             " (types are bool, int, float, string, or an enumeration of [types])");
            return std::nullopt;
        }
        return t;
    }

    /// A declaration "type" or { type = "...", ... }; returns the type and the table if any.
    std::optional<value_type> parse_declared_type(toml::node& v, const toml::table** table_out) {
        *table_out = nullptr;
        if (auto* s = v.as_string()) return parse_type(s->get(), pos_of(v));
        if (auto* t = v.as_table()) {
            *table_out = t;
            auto* tn = t->get("type");
            if (!tn) {
                error(pos_of(v), "a declaration table needs a 'type', e.g. { type = \"bool\" }");
                return std::nullopt;
            }
            auto* ts = tn->as_string();
            if (!ts) {
                error(pos_of(*tn), "'type' must be a string naming a type");
                return std::nullopt;
            }
            auto type = parse_type(ts->get(), pos_of(*tn));
            if (type && type->base == base_type::string) {
                if (auto* c = t->get("capacity")) {
                    auto* i = c->as_integer();
                    if (!i || i->get() < 1 || i->get() > 4096) {
                        error(pos_of(*c), "capacity must be an integer from 1 to 4096");
                    } else {
                        type->capacity = static_cast<std::size_t>(i->get());
                    }
                }
            } else if (type && t->get("capacity")) {
                error(pos_of(*t->get("capacity")), "'capacity' applies to strings only");
            }
            return type;
        }
        error(pos_of(v), "expected a type name such as \"bool\", or a table such as { type = \"float\" }");
        return std::nullopt;
    }

    // ------------------------------------------------------------ [memory]
    void load_memory_table(toml::node& n) {
        auto* t = n.as_table();
        if (!t) return error(pos_of(n), "'memory' must be a table of memory keys: [memory]");
        reserved_as_behavior(*t, "memory", "the memory schema");
        if (auto* f = t->get("freshness")) {
            if (!f->is_number() || !(f->value_or(0.0) > 0) || !std::isfinite(f->value_or(0.0)))
                error(pos_of(*f), "freshness must be a positive number of seconds");
            else
                cfg_.default_freshness = f->value_or(5.0);
        }
        std::vector<memory_key> keys;
        load_memory_keys(*t, "", keys);
        std::sort(keys.begin(), keys.end(), [](const memory_key& a, const memory_key& b) {
            return a.where.line != b.where.line ? a.where.line < b.where.line : a.where.column < b.where.column;
        });
        for (auto& k : keys) {
            if (k.freshness <= 0) k.freshness = cfg_.default_freshness;
            bool clash = false;
            for (auto& other : cfg_.memory)
                if (other.name == k.name) {
                    error(k.where, "memory key '" + k.name + "' is declared twice (first on line " +
                                       std::to_string(other.where.line) + ")");
                    clash = true;
                } else if (other.cpp_name == k.cpp_name) {
                    error(k.where, "memory keys '" + other.name + "' and '" + k.name + "' both become the C++ name '" +
                                       k.cpp_name + "'");
                    clash = true;
                }
            if (!clash) cfg_.memory.push_back(std::move(k));
        }
    }

    /// { type = "bool", ... }, not a table of nested keys. A key other than
    /// the declaration's options makes it nested keys only if its value can
    /// declare a key (a type name or a table): { type = "bool", fresh = 1 }
    /// is a declaration with a misspelt option, reported by check_keys.
    static bool is_declaration_table(const toml::table& t) {
        if (!t.get("type") || !t.get("type")->is_string()) return false;
        for (auto&& [k, v] : t)
            if (k.str() != "type" && k.str() != "freshness" && k.str() != "capacity" && k.str() != "description" &&
                (v.is_string() || v.is_table()))
                return false;
        return true;
    }

    /// Nested tables of memory keys, [memory.cup] or cup.holding = ...: TOML
    /// does not limit how deep they go, the recursion here does.
    static constexpr int max_key_parts = 100;

    void load_memory_keys(toml::table& t, const std::string& prefix, std::vector<memory_key>& out, int parts = 1) {
        for (auto&& [k, v] : t) {
            const std::string part(k.str());
            if (prefix.empty() && (part == "freshness" || part == "postcondition" || part == "exception" || part == "exceptions" || part == "implementations" || part == "params" || part == "timeout")) continue;
            const std::string name = prefix.empty() ? part : prefix + "." + part;
            auto* sub = v.as_table();
            if (sub && !is_declaration_table(*sub)) {
                if (sub->empty()) {
                    error(pos_of(k), "memory key '" + name + "' has no type");
                    continue;
                }
                if (parts >= max_key_parts) {
                    error(pos_of(k), "memory key '" + name.substr(0, 200) + (name.size() > 200 ? "...'" : "'") +
                                         " has more than " + std::to_string(max_key_parts) + " parts");
                    continue;
                }
                load_memory_keys(*sub, name, out, parts + 1);
                continue;
            }
            const position where = pos_of(k);
            if (!check_key_name(name, where)) continue;
            const toml::table* decl = nullptr;
            auto type = parse_declared_type(v, &decl);
            if (!type) continue;
            memory_key key;
            key.name = name;
            key.cpp_name = name;
            std::replace(key.cpp_name.begin(), key.cpp_name.end(), '.', '_');
            key.type = *type;
            key.freshness = -1;
            key.where = where;
            if (decl) {
                check_keys(*decl, keys_of({"type", "freshness", "capacity", "description"}), "memory key '" + name + "'");
                if (auto* f = decl->get("freshness")) {
                    const double fv = f->value_or(-1.0);
                    if (!f->is_number() || !(fv > 0) || !std::isfinite(fv))
                        error(pos_of(*f), "freshness must be a positive number of seconds");
                    else
                        key.freshness = fv;
                }
            }
            out.push_back(std::move(key));
        }
    }

    bool check_key_name(const std::string& name, position where) {
        std::size_t start = 0;
        while (true) {
            const std::size_t dot = name.find('.', start);
            const std::string seg = name.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
            if (!is_identifier(seg)) {
                error(where, "memory key '" + name +
                                 "' is not a dotted name (each part: letters, digits and '_', not starting with a digit)");
                return false;
            }
            if ((start == 0 && (seg == "m" || seg == "self")) || seg == "and" || seg == "or" || seg == "not" ||
                seg == "True" || seg == "False" || seg == "true" || seg == "false") {
                error(where, "memory key '" + name + "' uses '" + seg + "', a word of the condition language");
                return false;
            }
            if (dot == std::string::npos) break;
            start = dot + 1;
        }
        std::string cpp = name;
        std::replace(cpp.begin(), cpp.end(), '.', '_');
        if (const std::string p = identifier_problem(cpp); !p.empty()) {
            error(where, "memory key '" + name + "' becomes the C++ name '" + cpp + "', which is " + p);
            return false;
        }
        return true;
    }

    // ------------------------------------------------------------ behaviors
    condition read_condition(toml::node& n, const std::string& what) {
        condition c;
        auto* s = n.as_string();
        if (!s) {
            error(pos_of(n), what + " must be a string holding a condition, e.g. \"m.isnow(cup.holding == true)\"");
            c.char_positions.push_back(pos_of(n));
            return c;
        }
        c.text = s->get();
        c.char_positions = map_string(src_, n, c.text);
        c.valid = true;  // readable; the checker parses it
        return c;
    }

    static raw_value raw_of(const toml::node& v) {
        raw_value r;
        r.where = pos_of(v);
        if (auto* b = v.as_boolean()) {
            r.kind = raw_value::boolean;
            r.bool_value = b->get();
        } else if (auto* i = v.as_integer()) {
            r.kind = raw_value::integer;
            r.int_value = i->get();
        } else if (auto* f = v.as_floating_point()) {
            r.kind = raw_value::floating;
            r.float_value = f->get();
        } else if (auto* s = v.as_string()) {
            r.kind = raw_value::string;
            r.string_value = s->get();
        }
        return r;
    }

    void load_behavior(const toml::key& key, toml::node& node) {
        const std::string name(key.str());
        const position where = pos_of(key);
        auto* t = node.as_table();
        if (!t) {
            error(where, "top-level key '" + name + "' is not a behavior; a behavior is a table: [" + name +
                             "] with a postcondition");
            return;
        }
        behavior b;
        b.name = name;
        b.where = where;
        // A bad name is reported, and the behavior is still read: its other
        // errors are found, and a child naming it is not "undeclared".
        if (const std::string p = identifier_problem(name); !p.empty())
            error(where, "behavior name '" + name + "' is " + p);
        check_keys(*t,
                   keys_of({"description", "params", "postcondition", "exception", "exceptions", "timeout",
                            "implementations", "selector", "reward", "retry_next"}),
                   "behavior '" + name + "'");
        if (auto* d = t->get("description")) {
            if (auto* s = d->as_string()) b.description = s->get();
            else error(pos_of(*d), "description must be a string");
        }
        if (auto* p = t->get("params")) load_params(b, *p);
        if (auto* pc = t->get("postcondition")) {
            b.postcondition = read_condition(*pc, "postcondition");
        } else {
            const std::string reserved = nearest_name(name, {"borg", "types", "memory"});
            error(where, "behavior '" + name + "' has no postcondition; " +
                             (reserved.empty() ? "write postcondition = \"False\" for one that runs until stopped"
                                               : "did you mean the reserved table [" + reserved + "]?"));
        }
        if (t->get("exception") && t->get("exceptions"))
            error(pos_of(*t->get("exceptions")), "behavior '" + name + "' has both 'exception' and 'exceptions'; list them all in exceptions = [...]");
        if (auto* e = t->get("exception")) {
            if (e->is_array())
                error(pos_of(*e), "exception must be one condition; write a list as exceptions = [\"...\", \"...\"]");
            else
                b.exceptions.push_back(read_condition(*e, "exception"));
        }
        if (auto* e = t->get("exceptions")) {
            if (auto* arr = e->as_array()) {
                for (auto& x : *arr) b.exceptions.push_back(read_condition(x, "each exception"));
            } else {
                error(pos_of(*e), "exceptions must be a list of conditions: exceptions = [\"...\", \"...\"]");
            }
        }
        if (auto* to = t->get("timeout")) {
            const double v = to->value_or(-1.0);
            if (!to->is_number() || !(v > 0) || !std::isfinite(v))
                error(pos_of(*to), "timeout must be a positive number of seconds");
            else
                b.timeout = v;
        }
        if (auto* s = t->get("selector")) {
            auto* str = s->as_string();
            const auto& names = selector_names();
            if (!str || std::find(names.begin(), names.end(), str->get()) == names.end()) {
                std::string list;
                for (auto& n : names) list += (list.empty() ? "" : ", ") + n;
                error(pos_of(*s), "unknown selector" + (str ? " '" + str->get() + "'" + did_you_mean(str->get(), names) : std::string{}) +
                                      " (the selectors are " + list + ")");
            } else {
                b.selector = str->get();
            }
        }
        if (auto* r = t->get("reward")) {
            auto* str = r->as_string();
            if (!str || (str->get() != "success" && str->get() != "success_per_second"))
                error(pos_of(*r), "reward must be \"success\" or \"success_per_second\"");
            else
                b.reward = str->get();
        }
        if (auto* r = t->get("retry_next")) {
            auto* i = r->as_integer();
            if (!i || i->get() < 0 || i->get() > 1000)
                error(pos_of(*r), "retry_next must be an integer from 0 to 1000");
            else
                b.retry_next = i->get();
        }
        if (auto* im = t->get("implementations")) load_implementations(b, *im);
        if (b.implementations.empty() && !t->get("implementations")) {
            implementation i;
            i.name = name + "_1";
            i.where = where;
            b.implementations.push_back(std::move(i));
        }
        cfg_.behaviors.push_back(std::move(b));
    }

    void load_params(behavior& b, toml::node& n) {
        auto* t = n.as_table();
        if (!t) return error(pos_of(n), "params must be a table: params = { location = \"location\" }");
        std::vector<std::pair<const toml::key*, toml::node*>> entries;
        for (auto&& [k, v] : *t) entries.emplace_back(&k, &v);
        std::sort(entries.begin(), entries.end(), [](const auto& a, const auto& c) {
            const auto pa = pos_of(*a.first), pc = pos_of(*c.first);
            return pa.line != pc.line ? pa.line < pc.line : pa.column < pc.column;
        });
        for (auto& [k, v] : entries) {
            const std::string pname(k->str());
            if (const std::string p = identifier_problem(pname); !p.empty()) {
                error(pos_of(*k), "parameter name '" + pname + "' is " + p);
                continue;
            }
            const toml::table* decl = nullptr;
            auto type = parse_declared_type(*v, &decl);
            if (!type) continue;
            parameter p;
            p.name = pname;
            p.type = *type;
            p.where = pos_of(*k);
            if (decl) {
                check_keys(*decl, keys_of({"type", "default", "capacity", "description"}), "parameter '" + pname + "'");
                if (auto* d = decl->get("default"))
                    p.default_value = typed_constant(cfg_, diag_, raw_of(*d), p.type, "the default of parameter '" + pname + "'");
            }
            b.params.push_back(std::move(p));
        }
    }

    void load_implementations(behavior& b, toml::node& n) {
        if (auto* arr = n.as_array()) {
            if (arr->empty()) error(pos_of(n), "behavior '" + b.name + "' lists no implementations; remove the key to get one named '" + b.name + "_1'");
            for (auto& x : *arr) {
                auto* s = x.as_string();
                if (!s) {
                    error(pos_of(x), "implementations must be names (strings) or tables of implementations");
                    continue;
                }
                add_implementation(b, s->get(), pos_of(x), nullptr);
            }
            return;
        }
        if (auto* t = n.as_table()) {
            if (t->empty()) error(pos_of(n), "behavior '" + b.name + "' lists no implementations");
            std::vector<std::pair<const toml::key*, toml::node*>> entries;
            for (auto&& [k, v] : *t) entries.emplace_back(&k, &v);
            std::sort(entries.begin(), entries.end(), [](const auto& a, const auto& c) {
                const auto pa = pos_of(*a.first), pc = pos_of(*c.first);
                return pa.line != pc.line ? pa.line < pc.line : pa.column < pc.column;
            });
            for (auto& [k, v] : entries) {
                auto* it = v->as_table();
                if (!it) {
                    error(pos_of(*v), "implementation '" + std::string(k->str()) + "' must be a table, e.g. { children = [...] }");
                    continue;
                }
                add_implementation(b, std::string(k->str()), pos_of(*k), it);
            }
            return;
        }
        error(pos_of(n), "implementations must be a list of names: implementations = [\"a\", \"b\"], or a table of implementations");
    }

    void add_implementation(behavior& b, const std::string& name, position where, toml::table* t) {
        if (const std::string p = identifier_problem(name); !p.empty())
            return error(where, "implementation name '" + name + "' is " + p);
        for (auto& other : b.implementations)
            if (other.name == name) return error(where, "duplicate implementation '" + name + "' in behavior '" + b.name + "'");
        implementation impl;
        impl.name = name;
        impl.where = where;
        if (t) {
            check_keys(*t, keys_of({"description", "children"}), "implementation '" + name + "'");
            if (auto* d = t->get("description")) {
                if (auto* s = d->as_string()) impl.description = s->get();
                else error(pos_of(*d), "description must be a string");
            }
            if (auto* c = t->get("children")) {
                impl.children_declared = true;
                auto* arr = c->as_array();
                if (!arr) {
                    error(pos_of(*c), "children must be a list of tables: children = [ { name = \"grab\", behavior = \"grab_object\" } ]");
                } else {
                    for (auto& x : *arr) load_child(impl, x);
                }
            }
        }
        b.implementations.push_back(std::move(impl));
    }

    void load_child(implementation& impl, toml::node& n) {
        auto* t = n.as_table();
        if (!t) return error(pos_of(n), "each child must be a table: { name = \"grab\", behavior = \"grab_object\", precondition = \"...\" }");
        check_keys(*t, keys_of({"name", "behavior", "params", "precondition", "stop_on_exception"}), "a child of implementation '" + impl.name + "'");
        child c;
        c.where = pos_of(n);
        auto* nm = t->get("name");
        auto* bh = t->get("behavior");
        if (!nm || !nm->is_string()) return error(nm ? pos_of(*nm) : c.where, "a child needs a name: name = \"grab\"");
        c.name = nm->as_string()->get();
        c.where = pos_of(*nm);
        if (const std::string p = identifier_problem(c.name); !p.empty()) return error(c.where, "child name '" + c.name + "' is " + p);
        for (auto& other : impl.children)
            if (other.name == c.name) return error(c.where, "duplicate child '" + c.name + "' in implementation '" + impl.name + "'");
        if (!bh || !bh->is_string()) return error(bh ? pos_of(*bh) : c.where, "child '" + c.name + "' needs a behavior: behavior = \"grab_object\"");
        c.behavior = bh->as_string()->get();
        c.behavior_where = pos_of(*bh);
        if (auto* pre = t->get("precondition")) {
            c.precondition = read_condition(*pre, "precondition");
        } else {
            c.precondition.text = "True";
            c.precondition.char_positions.assign(5, c.where);
            c.precondition.valid = true;
        }
        if (auto* s = t->get("stop_on_exception")) {
            if (auto* b = s->as_boolean()) c.stop_on_exception = b->get();
            else error(pos_of(*s), "stop_on_exception must be true or false");
        }
        if (auto* p = t->get("params")) {
            if (!p->is_table()) error(pos_of(*p), "params of a child must be a table: params = { object = \"cup\" }");
            else {
                std::vector<std::pair<const toml::key*, const toml::node*>> entries;
                for (auto&& [k, v] : *p->as_table()) entries.emplace_back(&k, &v);
                std::sort(entries.begin(), entries.end(), [](const auto& a, const auto& b) {
                    const auto pa = pos_of(*a.first), pb = pos_of(*b.first);
                    return pa.line != pb.line ? pa.line < pb.line : pa.column < pb.column;
                });
                for (auto& [k, v] : entries) {
                    raw_param rp;
                    rp.name = std::string(k->str());
                    rp.name_where = pos_of(*k);
                    rp.value = raw_of(*v);
                    c.raw_params.push_back(std::move(rp));
                }
            }
        }
        impl.children.push_back(std::move(c));
    }

};

}  // namespace

void load_config(const source_file& src, config& cfg, diagnostics& diag) {
    loader l(src, cfg, diag);
    l.load();
}

}  // namespace borg::gen
