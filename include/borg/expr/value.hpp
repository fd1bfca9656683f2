// borg/expr/value.hpp - the value types of the condition language.
//
// Every value in a condition is one of: bool, integer (std::int64_t),
// float (double), string (std::string_view onto a borg::string or a
// literal), or one enumeration. `condition_value_t<T>` maps a C++ type onto
// the one a condition computes with.
#pragma once

#include <concepts>
#include <cstdint>
#include <string_view>
#include <type_traits>

#include "borg/string.hpp"

namespace borg::expr {

template <class T>
concept boolean_value = std::same_as<std::remove_cvref_t<T>, bool>;
template <class T>
concept integer_value = std::integral<std::remove_cvref_t<T>> && !boolean_value<T> &&
                        !std::same_as<std::remove_cvref_t<T>, char>;
template <class T>
concept float_value = std::floating_point<std::remove_cvref_t<T>>;
template <class T>
concept number_value = integer_value<T> || float_value<T>;
template <class T>
concept string_value = std::convertible_to<const T&, std::string_view> &&
                       !boolean_value<T> && !number_value<T>;
template <class T>
concept enum_value = std::is_enum_v<std::remove_cvref_t<T>>;

/// A C++ type a condition can hold as a value.
template <class T>
concept condition_value_type =
    boolean_value<T> || number_value<T> || string_value<T> || enum_value<T>;

namespace detail {
template <class T>
struct normalize;
template <boolean_value T>
struct normalize<T> {
    using type = bool;
};
template <integer_value T>
struct normalize<T> {
    using type = std::int64_t;
};
template <float_value T>
struct normalize<T> {
    using type = double;
};
template <string_value T>
    requires(!enum_value<T>)
struct normalize<T> {
    using type = std::string_view;
};
template <enum_value T>
struct normalize<T> {
    using type = std::remove_cvref_t<T>;
};
}  // namespace detail

/// The type a condition computes with for a C++ value of type T.
template <condition_value_type T>
using condition_value_t = typename detail::normalize<std::remove_cvref_t<T>>::type;

/// A value that may be unknown: a memory key never written, an integer
/// overflow or a division by zero. Comparisons with an unknown are false.
template <class T>
struct maybe {
    T value{};
    bool known = false;
};

template <class T>
constexpr maybe<T> known(T v) noexcept {
    return {v, true};
}

/// A value that cannot be unknown (a literal, or a key read inside
/// m.isnow once it is fresh): `known` is a constant, so a test of it
/// costs nothing, and no flag is built next to the value (g++ would pass
/// such a pair of bools through the stack). It is a maybe<T> where one is
/// needed.
template <class T>
struct known_value {
    T value;
    static constexpr bool known = true;
    constexpr operator maybe<T>() const noexcept { return {value, true}; }
};

}  // namespace borg::expr
