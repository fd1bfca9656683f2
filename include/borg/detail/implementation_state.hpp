// borg/detail/implementation_state.hpp - what a running implementation holds
// (the user's object and the instances of its children), how the tick
// reaches each child and its declaration, and what a behavior's
// implementations need of the shared rare paths.
#pragma once

#include <cstddef>
#include <type_traits>

#include "borg/declaration_list.hpp"

#include "borg/detail/child_slots.hpp"
#include "borg/detail/implementation_hooks.hpp"
#include "borg/detail/type_list_operations.hpp"
#include "borg/graph.hpp"
#include "borg/type_list.hpp"

namespace borg {

template <class Behavior>
class behavior_instance;

namespace detail {

/// The running state of implementation I: the user's object and the
/// instances of its children.
template <class I>
struct implementation_state {
    using declaration = I;
    // No constructor of its own to compile per implementation:
    // implementation_storage::build default-initializes it, which runs these
    // initializers member by member (value-initializing it, or `{}`, would
    // first zero all of its bytes, the storage below every child, at every start).
    typename I::type implementation{};
    typename child_slots_for<behavior_instance, child_behaviors_t<I>>::type children{};
};

/// The K-th child declaration of implementation I, as a constant: read in
/// the tick without a call.
template <class I, std::size_t K>
inline constexpr const auto& child_declaration_v = declaration_at<K>(children_of<I>());

/// The instance type of the K-th child of implementation I, and its slot in
/// implementation_state<I>::children. The tick reaches a child by a cast to
/// its slot, a type, rather than through child_at, a function that would be
/// compiled once per child.
template <class I, std::size_t K>
using child_instance_t = behavior_instance<type_at_t<child_behaviors_t<I>, K>>;
template <class I, std::size_t K>
using child_slot_t = child_slot<K, child_instance_t<I, K>>;

/// The K-th exception of behavior B, as a constant.
template <class B, std::size_t K>
inline constexpr const auto& exception_v = declaration_at<K>(B::exceptions);

/// Whether any of a behavior's implementations may have on_start or
/// on_stop: a step none of them needs is not compiled for the behavior
/// (any_has_children, in borg/graph.hpp, says the same of children).
template <class Implementations>
struct any_may_have_on_start;
template <class... I>
struct any_may_have_on_start<type_list<I...>> : std::bool_constant<(may_have_on_start_v<typename I::type> || ...)> {};
template <class Implementations>
struct any_may_have_on_stop;
template <class... I>
struct any_may_have_on_stop<type_list<I...>> : std::bool_constant<(may_have_on_stop_v<typename I::type> || ...)> {};

template <class Implementations>
struct any_may_have_update;
/// may_have_update_v<T>, or false for a T that is not defined (an
/// implementation without a C++ type is its own build error,
/// implementation_type_is_defined; it adds none here).
template <class T, bool = is_complete<T>::value>
inline constexpr bool defined_and_may_update_v = false;
template <class T>
inline constexpr bool defined_and_may_update_v<T, true> = may_have_update_v<T>;
template <class... I>
struct any_may_have_update<type_list<I...>> : std::bool_constant<(defined_and_may_update_v<typename I::type> || ...)> {};

/// Whether an implementation of one of Behaviors (a type_list) may have
/// update(ctx): then a tick has work to do even when nothing changed.
template <class Behaviors>
struct some_behavior_may_update {  // not a type_list: a graph that is its own build error
    static constexpr bool value = false;
};
template <class... B>
struct some_behavior_may_update<type_list<B...>> {
    // an array, not a fold: a graph may have a thousand behaviors (borg/detail/in_order.hpp)
    static constexpr bool each[] = {false, any_may_have_update<typename B::implementations>::value...};
    static constexpr bool value = [] {
        for (const bool b : each)
            if (b) return true;
        return false;
    }();
};

}  // namespace detail

}  // namespace borg
