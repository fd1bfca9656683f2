// Rules for the names behaviors.config declares.
#pragma once

#include <string>
#include <string_view>

namespace borg::gen {

/// [A-Za-z_][A-Za-z0-9_]*
[[nodiscard]] bool is_identifier(std::string_view s) noexcept;
/// A C++ keyword or alternative token (class, and, new, ...).
[[nodiscard]] bool is_cpp_keyword(std::string_view s) noexcept;
/// A word of the condition language: m, self, and, or, not, True, False, true, false.
[[nodiscard]] bool is_condition_word(std::string_view s) noexcept;
/// Why `s` cannot be a C++ name of the generated header, or empty if it can.
[[nodiscard]] std::string identifier_problem(std::string_view s);
/// A member of an enumeration as a C++ name: "living room" -> living_room.
[[nodiscard]] std::string cpp_member_name(std::string_view member);

}  // namespace borg::gen
