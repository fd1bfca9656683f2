// borg/behavior_declaration.hpp - what borg-gen declares of each behavior:
// its parameters, postcondition, exceptions, timeout, selector and
// implementations (with their children when behaviors.config lists them).
//
// A behavior declaration B has
//   B::name, B::description          std::string_view
//   B::params_type                   the parameter struct (an aggregate)
//   B::postcondition                 a borg::named_condition
//   B::exceptions                    a borg::declaration_list of named_conditions
//   B::timeout                       seconds, or borg::no_timeout
//   B::selector                      borg::selector_kind
//   B::reward, B::retry_next         borg::reward_kind, unsigned (see select/)
//   B::implementations               borg::type_list of implementation declarations
// An implementation declaration I has
//   I::name                          std::string_view
//   using type = ...                 the C++ type that implements it
//   I::children_declared             true when behaviors.config lists its children
//   I::children                      a borg::declaration_list of child_declarations
#pragma once

#include <limits>
#include <string_view>

#include "borg/declaration_list.hpp"

#include "borg/expr/named_condition.hpp"
#include "borg/expr/terminals.hpp"

namespace borg {

/// The timeout of a behavior that has none.
inline constexpr double no_timeout = std::numeric_limits<double>::infinity();

/// How a behavior chooses among its implementations at each start.
enum class selector_kind { interval_estimation, ucb1, thompson, epsilon_greedy, round_robin, fixed };

/// What a bandit selector counts as reward: success (1) or failure (0), or
/// successes per second of duration (prefers faster successes).
enum class reward_kind { success, success_per_second };

/// What `ab.<behavior>(params)` gives: a behavior to use as a child, with
/// its parameters.
template <class Behavior>
struct behavior_spec {
    using behavior = Behavior;
    typename Behavior::params_type params{};
};

/// One child of an implementation: a behavior with its parameters, the
/// precondition that starts it, and whether an exception stops it.
template <class Behavior, class Precondition>
struct child_declaration {
    using behavior = Behavior;
    std::string_view name;
    typename Behavior::params_type params;
    Precondition precondition;
    bool stop_on_exception = false;
};

/// `borg::declare_child<grab_object>("grab", {.object = "cup"}, precondition, true)`:
/// name, parameters, the precondition that starts it (a borg::named_condition),
/// and whether an exception of the child stops it.
template <class Behavior, class Precondition>
constexpr child_declaration<Behavior, Precondition> declare_child(
    std::string_view name, typename Behavior::params_type params, Precondition precondition,
    bool stop_on_exception = false) noexcept {
    return {name, params, precondition, stop_on_exception};
}

/// The same from the catalog: `borg::declare_child("grab", ab.grab_object({.object = "cup"}), precondition)`.
/// (Precondition comes first so that declare_child<B>(name, {...}, ...) picks the overload above.)
template <class Precondition, class Behavior>
constexpr child_declaration<Behavior, Precondition> declare_child(std::string_view name,
                                                                  const behavior_spec<Behavior>& spec,
                                                                  Precondition precondition,
                                                                  bool stop_on_exception = false) noexcept {
    return {name, spec.params, precondition, stop_on_exception};
}

/// A precondition written in C++: `borg::when(borg::isnow(mem::cup_visible == true))`,
/// or with the text traces show: `borg::when("cup visible", ...)`.
template <expr::condition_node E>
constexpr auto when(E e) noexcept {
    return expr::named_condition<E>{"(a condition written in C++)", e};
}
template <expr::condition_node E>
constexpr auto when(std::string_view text, E e) noexcept {
    return expr::named_condition<E>{text, e};
}

/// The precondition that always holds: the child starts with its parent.
inline constexpr expr::named_condition<expr::literal<bool>> always{"True", expr::literal<bool>{true}};

/// The children of an implementation written in C++:
///   static constexpr auto children = borg::children(borg::declare_child(...), ...);
template <class... Children>
constexpr auto children(Children... c) noexcept {
    return declarations(c...);
}

}  // namespace borg
