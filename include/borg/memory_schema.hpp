// borg/memory_schema.hpp - the typed declaration of what memory holds.
//
// borg-gen emits one key declaration per memory key of behaviors.config:
//
//   struct cup_holding {
//       static constexpr std::string_view name = "cup.holding";
//       using type = bool;                       // bool, std::int64_t, double, borg::string<N>, an enum
//       static constexpr double freshness = 5.0; // seconds an observation counts as "now"
//       static constexpr std::size_t index = 0;  // position in the schema
//   };
//
// An array key (`"robot.sonar" = "float[16]"`) declares its element type
// and the number of elements:
//
//   struct robot_sonar {
//       static constexpr std::string_view name = "robot.sonar";
//       using type = double;                     // each element's
//       static constexpr std::size_t extent = 16;
//       static constexpr double freshness = 0.5; // per element
//       static constexpr std::size_t index = 3;
//   };
//
// and a schema `struct memory_schema { using keys = borg::type_list<...>; };`.
#pragma once

#include <concepts>
#include <cstddef>
#include <string_view>
#include <type_traits>

#include "borg/expr/node.hpp"
#include "borg/expr/value.hpp"
#include "borg/fixed_string.hpp"
#include "borg/type_list.hpp"

namespace borg {

/// A memory key declaration.
template <class K>
concept memory_key_declaration = requires {
    { K::name } -> std::convertible_to<std::string_view>;
    typename K::type;
    { K::freshness } -> std::convertible_to<double>;
    { K::index } -> std::convertible_to<std::size_t>;
} && expr::condition_value_type<typename K::type>;

using expr::array_key;

/// The number of elements of Key: its extent for an array key, 0 for any other.
template <class Key>
inline constexpr std::size_t key_extent_v = [] {
    if constexpr (array_key<Key>) return static_cast<std::size_t>(Key::extent);
    else return std::size_t{0};
}();

/// A memory schema: `Schema::keys` is a type_list of key declarations.
template <class S>
concept memory_schema = requires { typename S::keys; };

namespace detail {
template <fixed_string Name, class Keys>
struct key_named;
template <fixed_string Name>
struct key_named<Name, type_list<>> {
    using type = void;
};
template <fixed_string Name, class K, class... Rest>
struct key_named<Name, type_list<K, Rest...>> {
    using type = std::conditional_t<K::name == Name.view(), K, typename key_named<Name, type_list<Rest...>>::type>;
};
}  // namespace detail

/// The declaration of the key called Name in Schema, or void.
template <memory_schema Schema, fixed_string Name>
using find_key_t = typename detail::key_named<Name, typename Schema::keys>::type;

/// The declaration of the key called Name in Schema; a build error naming
/// the key if Schema has none: `borg::key_named_t<memory_schema, "cup.holding">`.
template <memory_schema Schema, fixed_string Name>
struct key_named {
    static_assert(!std::is_void_v<find_key_t<Schema, Name>>,
                  "borg memory: no memory key of that name is declared in [memory]");
    using type = find_key_t<Schema, Name>;
};
template <memory_schema Schema, fixed_string Name>
using key_named_t = typename key_named<Schema, Name>::type;

}  // namespace borg
