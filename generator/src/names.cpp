#include "names.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <map>
#include <vector>

namespace borg::gen {

namespace {

struct macro_name {
    std::string_view name;
    macro_origin origin;
};

// Sorted by name (scripts/update-macro-names writes it so; checked below).
constexpr macro_name macro_names[] = {
#include "macro_names.inc"
};

constexpr bool sorted_by_name() {
    for (std::size_t i = 1; i < std::size(macro_names); ++i)
        if (!(macro_names[i - 1].name < macro_names[i].name)) return false;
    return true;
}
static_assert(sorted_by_name(), "macro_names.inc must be sorted by name: run scripts/update-macro-names");

bool starts_with(std::string_view s, std::string_view prefix) { return s.substr(0, prefix.size()) == prefix; }

std::string join(const std::vector<std::string_view>& names) {
    std::string out;
    for (auto n : names) out += (out.empty() ? "" : ", ") + std::string(n);
    return out;
}

/// The members every generated struct of one kind has (emit_header.cpp).
const std::vector<std::string_view> behavior_members{
    "name",    "description", "params_type", "memory_schema", "self",       "postcondition",
    "exceptions", "timeout",  "selector",    "reward",        "retry_next", "implementations"};
const std::vector<std::string_view> key_members{"name", "type", "freshness", "index"};

bool is_one_of(std::string_view s, const std::vector<std::string_view>& names) {
    return std::find(names.begin(), names.end(), s) != names.end();
}

/// At most one insertion, deletion, substitution or swap of neighbours turns a into b.
bool within_one_edit(std::string_view a, std::string_view b) {
    if (a.size() > b.size()) std::swap(a, b);
    if (b.size() - a.size() > 1) return false;
    std::size_t i = 0;
    while (i < a.size() && a[i] == b[i]) ++i;
    if (i == a.size()) return true;  // equal, or b has one more at the end
    if (a.size() == b.size())
        return a.substr(i + 1) == b.substr(i + 1) ||
               (i + 1 < a.size() && a[i] == b[i + 1] && a[i + 1] == b[i] && a.substr(i + 2) == b.substr(i + 2));
    return a.substr(i) == b.substr(i + 1);
}

/// s in lower case, without '_': onStart, On_Start and on_start are one.
std::string folded(std::string_view s) {
    std::string out;
    for (char c : s)
        if (c != '_') out += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return out;
}

/// The hook an implementation's name is or looks like (update, on_start,
/// on_stop), or empty. Its C++ class has that name as its injected class
/// name, which borg's check of implementations takes for a member of that
/// name: a hook it cannot call (a constructor), or a hook misspelt.
std::string_view hook_named_like(std::string_view name) {
    for (std::string_view hook : {"update", "on_start", "on_stop"})
        if (within_one_edit(name, hook) || folded(name) == folded(hook)) return hook;
    return {};
}

}  // namespace

bool is_identifier(std::string_view s) noexcept {
    if (s.empty()) return false;
    if (!(std::isalpha(static_cast<unsigned char>(s[0])) || s[0] == '_')) return false;
    for (char c : s)
        if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_')) return false;
    return true;
}

bool is_cpp_keyword(std::string_view s) noexcept {
    static constexpr std::array<std::string_view, 97> words{
        "alignas", "alignof", "and", "and_eq", "asm", "auto", "bitand", "bitor", "bool", "break", "case",
        "catch", "char", "char8_t", "char16_t", "char32_t", "class", "compl", "concept", "const",
        "consteval", "constexpr", "constinit", "const_cast", "continue", "co_await", "co_return",
        "co_yield", "decltype", "default", "delete", "do", "double", "dynamic_cast", "else", "enum",
        "explicit", "export", "extern", "false", "float", "for", "friend", "goto", "if", "inline", "int",
        "long", "mutable", "namespace", "new", "noexcept", "not", "not_eq", "nullptr", "operator", "or",
        "or_eq", "private", "protected", "public", "register", "reinterpret_cast", "requires", "return",
        "short", "signed", "sizeof", "static", "static_assert", "static_cast", "struct", "switch",
        "template", "this", "thread_local", "throw", "true", "try", "typedef", "typeid", "typename",
        "union", "unsigned", "using", "virtual", "void", "volatile", "wchar_t", "while", "xor", "xor_eq",
        "final", "override", "import", "module",
        "typeof"};  // g++ and clang, -std=gnu++NN
    for (auto w : words)
        if (w == s) return true;
    return false;
}

bool is_condition_word(std::string_view s) noexcept {
    return s == "m" || s == "self" || s == "and" || s == "or" || s == "not" || s == "True" || s == "False" ||
           s == "true" || s == "false";
}

bool is_reserved_identifier(std::string_view s) noexcept {
    return s.find("__") != std::string_view::npos ||
           (s.size() > 1 && s[0] == '_' && std::isupper(static_cast<unsigned char>(s[1])));
}

std::optional<macro_origin> macro_named(std::string_view s) noexcept {
    const auto* end = std::end(macro_names);
    const auto* it = std::lower_bound(std::begin(macro_names), end, s,
                                      [](const macro_name& m, std::string_view n) { return m.name < n; });
    if (it == end || it->name != s) return std::nullopt;
    return it->origin;
}

std::string macro_problem(std::string_view s) {
    if (starts_with(s, "BORG_")) return "in the prefix BORG_, which borg's headers keep for their macros";
    if (starts_with(s, "BOOST_")) return "in the prefix BOOST_, which Boost's headers keep for their macros";
    const auto origin = macro_named(s);
    if (!origin) return {};
    switch (*origin) {
        case macro_origin::compiler: return "a macro the compiler predefines";
        case macro_origin::gnu_mode:
            return "a macro g++ and clang predefine with -std=gnu++20 and gnu++23 (CMake's default)";
        case macro_origin::standard_library: return "a macro of the C and C++ standard library headers";
        case macro_origin::system_headers: return "a macro of the system headers that borg's headers include";
    }
    return {};
}

std::string identifier_problem(std::string_view s) {
    if (s.empty()) return "an empty name";
    if (!is_identifier(s)) return "not a name (use letters, digits and '_', not starting with a digit)";
    if (is_cpp_keyword(s)) return "a C++ keyword";
    if (is_condition_word(s)) return "a word of the condition language";
    if (is_reserved_identifier(s)) return "reserved in C++ (it contains '__' or starts with '_' and a capital)";
    if (s == "std" || s == "boost" || s == "borg")
        return "the name of namespace " + std::string(s) + ", which it would hide in the generated header";
    if (std::string m = macro_problem(s); !m.empty()) return m;
    return {};
}

std::string cpp_member_name(std::string_view member) {
    // Each run of characters other than ASCII letters and digits (spaces,
    // punctuation, '_', every byte of a non-ASCII character) is one '_', so
    // that no "__" is made; a '_' before a leading capital is dropped.
    std::string out;
    for (char c : member) {
        if (std::isalnum(static_cast<unsigned char>(c))) out += c;
        else if (out.empty() || out.back() != '_') out += '_';
    }
    if (out.size() > 1 && out[0] == '_' && std::isupper(static_cast<unsigned char>(out[1]))) out.erase(0, 1);
    if (out.empty() || std::isdigit(static_cast<unsigned char>(out[0]))) out.insert(out.begin(), '_');
    // NULL_ is no macro, but a name made so is checked like any other.
    while (is_cpp_keyword(out) || macro_named(out)) out += '_';
    return out;
}

std::string member_name_problem(std::string_view cpp_name) {
    if (is_reserved_identifier(cpp_name)) return "reserved in C++ (it contains '__' or starts with '_' and a capital)";
    if (std::string m = macro_problem(cpp_name); !m.empty()) return m;  // the prefixes
    return {};
}

void check_generated_names(const config& cfg, const std::string& namespace_name, diagnostics& diag) {
    // The names of the generated namespace: each may be declared once.
    std::map<std::string, std::string> taken{
        {"keys", "the namespace of memory key declarations"},
        {"mem", "the namespace of memory keys as conditions"},
        {"children", "the namespace of the children as values"},
        {"memory_schema", "the memory schema"},
        {"all_behaviors", "the behavior catalog type"},
        {"ab", "the behavior catalog"},
        {"behavior_list", "the list of behaviors"},
        {"enumeration_list", "the list of enumerations"},
    };
    for (std::size_t start = 0; start <= namespace_name.size();) {
        const std::size_t sep = std::min(namespace_name.find("::", start), namespace_name.size());
        const std::string part = namespace_name.substr(start, sep - start);
        taken.emplace(part, "the generated namespace '" + part + "' (--namespace " + namespace_name + ")");
        start = sep + 2;
    }
    auto claim = [&](const std::string& name, const std::string& what, position where) {
        auto [it, inserted] = taken.emplace(name, what);
        if (!inserted) diag.error(where, "the C++ name '" + name + "' of " + what + " clashes with " + it->second);
        return inserted;
    };
    // A name that clashes is reported once: the names made from it (x_params,
    // x_declaration) are claimed only when it is free.
    // A name the loader refused (identifier_problem) is not checked again.
    for (auto& e : cfg.enumerations) claim(e.name, "enumeration '" + e.name + "'", e.where);
    std::vector<bool> behavior_name_free(cfg.behaviors.size());
    for (std::size_t bi = 0; bi != cfg.behaviors.size(); ++bi) {
        const behavior& b = cfg.behaviors[bi];
        behavior_name_free[bi] = identifier_problem(b.name).empty() && claim(b.name, "behavior '" + b.name + "'", b.where);
        if (behavior_name_free[bi]) claim(b.name + "_params", "the parameters of behavior '" + b.name + "'", b.where);
        for (auto& i : b.implementations) {
            if (const std::string_view hook = hook_named_like(i.name); !hook.empty()) {
                diag.error(i.where, "implementation name '" + i.name + "' is, or is one edit from, the hook name '" +
                                        std::string(hook) + "'; the class would have that name as a member (its own "
                                        "name), which borg takes for a hook it cannot call or a misspelt one");
                continue;
            }
            if (claim(i.name, "implementation '" + i.name + "' of behavior '" + b.name + "'", i.where))
                claim(i.name + "_declaration", "the declaration of implementation '" + i.name + "'", i.where);
        }
    }
    // A struct cannot have a member of its own name.
    for (std::size_t bi = 0; bi != cfg.behaviors.size(); ++bi) {
        const behavior& b = cfg.behaviors[bi];
        if (behavior_name_free[bi] && is_one_of(b.name, behavior_members))
            diag.error(b.where, "behavior name '" + b.name + "' is a member of every behavior's struct (" +
                                    join(behavior_members) + "); a struct cannot have a member of its own name");
        for (auto& p : b.params)
            if (p.name == b.name + "_params")
                diag.error(p.where, "parameter name '" + p.name + "' is the name of the struct it is a member of, "
                                    "the parameters of behavior '" + b.name +
                                    "'; a struct cannot have a member of its own name");
    }
    for (auto& k : cfg.memory)
        if (is_one_of(k.cpp_name, key_members))
            diag.error(k.where, "memory key '" + k.name + "' becomes the C++ name '" + k.cpp_name +
                                    "', a member of every memory key's struct (" + join(key_members) +
                                    "); a struct cannot have a member of its own name");
}

}  // namespace borg::gen
