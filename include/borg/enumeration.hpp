// borg/enumeration.hpp - names of the enumerations declared in [types].
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <string_view>
#include <type_traits>

namespace borg {

/// Specialised by the generated header for each enumeration E:
///   static constexpr std::string_view name;                 // "location"
///   static constexpr std::array<std::string_view, N> names; // {"kitchen", "living room", ...}
template <class E>
struct enumeration_traits;

template <class E>
concept declared_enumeration = std::is_enum_v<E> && requires {
    enumeration_traits<E>::name;
    enumeration_traits<E>::names;
};

/// The name of a member as written in behaviors.config ("living room").
template <declared_enumeration E>
constexpr std::string_view enum_name(E value) noexcept {
    constexpr auto& names = enumeration_traits<E>::names;
    const auto i = static_cast<std::size_t>(value);
    return i < names.size() ? names[i] : std::string_view{"<invalid>"};
}

/// The member named `name`, or nothing.
template <declared_enumeration E>
constexpr std::optional<E> enum_from_name(std::string_view name) noexcept {
    constexpr auto& names = enumeration_traits<E>::names;
    for (std::size_t i = 0; i != names.size(); ++i)
        if (names[i] == name) return static_cast<E>(i);
    return std::nullopt;
}

}  // namespace borg
