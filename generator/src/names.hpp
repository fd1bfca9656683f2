// The rules for the names behaviors.config introduces, all in one place:
// what a name may be anywhere (identifier_problem), how an enumeration
// member becomes a C++ name (cpp_member_name), and what each name may not
// clash with in the scopes of the generated header (check_generated_names).
// docs/config-names.md says the same for users.
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "diagnostics.hpp"
#include "model.hpp"

namespace borg::gen {

/// [A-Za-z_][A-Za-z0-9_]*
[[nodiscard]] bool is_identifier(std::string_view s) noexcept;
/// A C++ keyword or alternative token (class, and, new, ...), or typeof,
/// a keyword of g++ and clang in -std=gnu++ modes.
[[nodiscard]] bool is_cpp_keyword(std::string_view s) noexcept;
/// A word of the condition language: m, self, and, or, not, True, False, true, false.
[[nodiscard]] bool is_condition_word(std::string_view s) noexcept;
/// Reserved in C++ everywhere: contains "__", or '_' and a capital first.
[[nodiscard]] bool is_reserved_identifier(std::string_view s) noexcept;

/// Where a macro the generated header meets is defined (macro_names.inc).
enum class macro_origin { compiler, gnu_mode, standard_library, system_headers };
/// The origin of macro `s`, if the standard library, the system headers
/// borg's headers include or a supported compiler defines it.
[[nodiscard]] std::optional<macro_origin> macro_named(std::string_view s) noexcept;
/// Why `s` is or may become a macro ("a macro of ..."), or empty: a macro
/// of macro_names.inc, or a name in a prefix borg or Boost keeps for theirs.
[[nodiscard]] std::string macro_problem(std::string_view s);

/// Why `s` cannot be a C++ name of the generated header in any scope, or
/// empty if it can: not an identifier, a keyword, a word of the condition
/// language, reserved, a macro, or std, boost or borg (which it would hide).
/// Reads after "<what> 'name' is ...".
[[nodiscard]] std::string identifier_problem(std::string_view s);

/// A member of an enumeration as a C++ name: "living room" -> living_room,
/// "north - east" -> north_east, "über" -> _ber, "1st" -> _1st, "-Up" -> Up;
/// a keyword or a macro gets a trailing '_' (class_, NULL_, linux_). Never
/// reserved (no "__", no '_' and a capital first); it may be in a macro
/// prefix (BORG_X): see member_name_problem.
[[nodiscard]] std::string cpp_member_name(std::string_view member);
/// Why the C++ name of a member (cpp_member_name) cannot be used, or empty.
[[nodiscard]] std::string member_name_problem(std::string_view cpp_name);

/// The clashes of names within the scopes of the generated header: two
/// names of the namespace (behaviors, enumerations, implementations, the
/// names made from them and the generated ones), a name of the namespace
/// and the namespace itself, and a struct's name and its members (a
/// behavior's, a memory key's, a parameter struct's). Each at the name's
/// place in the config.
void check_generated_names(const config& cfg, const std::string& namespace_name, diagnostics& diag);

}  // namespace borg::gen
