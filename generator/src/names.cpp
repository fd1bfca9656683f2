#include "names.hpp"

#include <array>
#include <cctype>

namespace borg::gen {

bool is_identifier(std::string_view s) noexcept {
    if (s.empty()) return false;
    if (!(std::isalpha(static_cast<unsigned char>(s[0])) || s[0] == '_')) return false;
    for (char c : s)
        if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_')) return false;
    return true;
}

bool is_cpp_keyword(std::string_view s) noexcept {
    static constexpr std::array<std::string_view, 96> words{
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
        "final", "override", "import", "module"};
    for (auto w : words)
        if (w == s) return true;
    return false;
}

bool is_condition_word(std::string_view s) noexcept {
    return s == "m" || s == "self" || s == "and" || s == "or" || s == "not" || s == "True" || s == "False" ||
           s == "true" || s == "false";
}

std::string identifier_problem(std::string_view s) {
    if (s.empty()) return "an empty name";
    if (!is_identifier(s)) return "not a name (use letters, digits and '_', not starting with a digit)";
    if (is_cpp_keyword(s)) return "a C++ keyword";
    if (is_condition_word(s)) return "a word of the condition language";
    if (s.find("__") != std::string_view::npos || (s.size() > 1 && s[0] == '_' && std::isupper(static_cast<unsigned char>(s[1]))))
        return "reserved in C++ (it contains '__' or starts with '_' and a capital)";
    return {};
}

std::string cpp_member_name(std::string_view member) {
    std::string out;
    for (char c : member) out += std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
    if (out.empty() || std::isdigit(static_cast<unsigned char>(out[0]))) out.insert(out.begin(), '_');
    if (is_cpp_keyword(out)) out += '_';
    return out;
}

}  // namespace borg::gen
