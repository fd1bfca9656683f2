// borg/expr/node.hpp - what a condition expression is, and what it reads.
//
// A condition is a tree of small literal types (an expression template).
// Every node has:
//   value_type                 bool, std::int64_t, double, std::string_view or an enum
//   keys_read                  borg::type_list of the memory keys it reads
//   reads_child_status         true if a child's status appears in it
//   has_memory_query           true if m.isnow / m.wasever appears in it
//   elements_read              (optional) borg::type_list of the array elements it reads
//                              (expr::memory_element types, see terminals.hpp)
//   eval(env)                  borg::expr::maybe<value_type> (or known_value<value_type>,
//                              a value that cannot be unknown; see value.hpp)
#pragma once

#include <concepts>
#include <cstddef>
#include <type_traits>

#include "borg/attributes.hpp"
#include "borg/expr/value.hpp"
#include "borg/type_list.hpp"
#include "borg/detail/unqualified.hpp"

namespace borg::expr {

/// A node of a condition expression.
template <class T>
concept condition_node = requires {
    typename borg::detail::unqualified_t<T>::value_type;
    typename borg::detail::unqualified_t<T>::keys_read;
    { borg::detail::unqualified_t<T>::reads_child_status } -> std::convertible_to<bool>;
    { borg::detail::unqualified_t<T>::has_memory_query } -> std::convertible_to<bool>;
    requires borg::detail::unqualified_t<T>::is_condition_node;
};

/// The memory keys a condition reads, each once.
template <condition_node E>
using keys_read_t = typename borg::detail::unqualified_t<E>::keys_read;

/// A memory key declaration of an array key (`"robot.sonar" = "float[16]"`):
/// `type` is the element type and `extent` the number of elements.
template <class Key>
concept array_key = requires {
    { Key::extent } -> std::convertible_to<std::size_t>;
} && (Key::extent > 0);

namespace detail {
template <class E>
struct elements_read_of {
    using type = type_list<>;
};
template <class E>
    requires requires { typename E::elements_read; }
struct elements_read_of<E> {
    using type = typename E::elements_read;
};
}  // namespace detail

/// The array elements a condition reads (memory_element types), each once;
/// empty for a node that does not say.
template <class E>
using elements_read_t = typename detail::elements_read_of<borg::detail::unqualified_t<E>>::type;

/// True when a condition reads at least one memory key.
template <condition_node E>
inline constexpr bool reads_memory_v = keys_read_t<E>::size != 0;

/// True when a condition names the status of a child behavior.
template <condition_node E>
inline constexpr bool reads_child_status_v = borg::detail::unqualified_t<E>::reads_child_status;

/// True when m.isnow or m.wasever appears in a condition.
template <condition_node E>
inline constexpr bool has_memory_query_v = borg::detail::unqualified_t<E>::has_memory_query;

/// The value type a condition computes.
template <condition_node E>
using value_type_of_t = typename borg::detail::unqualified_t<E>::value_type;

/// A condition whose value is true or false: what a precondition,
/// postcondition or exception must be.
template <class E>
concept boolean_condition = condition_node<E> && std::same_as<value_type_of_t<E>, bool>;

template <class T>
concept number_type = std::same_as<T, std::int64_t> || std::same_as<T, double>;

/// Whether the bool condition e holds in env: true only when its value is
/// known and true. A node may answer this itself (`e.truth(env)`) with
/// plain bools, as `and`, `or`, `not` and m.isnow do, so that a chain of
/// them compiles to a chain of tests rather than values and flags.
template <class E, class Env>
BORG_INLINE constexpr bool truth(const E& e, const Env& env) noexcept {
    if constexpr (requires { e.truth(env); }) {
        return e.truth(env);
    } else {
        const auto v = e.eval(env);
        return v.known && v.value;
    }
}

}  // namespace borg::expr
