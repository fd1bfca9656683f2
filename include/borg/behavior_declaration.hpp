// borg/behavior_declaration.hpp - what borg-gen declares of each behavior:
// its parameters, postcondition, exceptions, timeout, selector and
// implementations (with their children when behaviors.config lists them).
//
// A behavior declaration B has
//   B::name, B::description          std::string_view
//   B::params_type                   the parameter struct (an aggregate)
//   B::postcondition                 a borg::named_condition
//   B::exceptions                    a boost::hana::tuple of named_conditions
//   B::timeout                       seconds, or borg::no_timeout
//   B::selector                      borg::selector_kind
//   B::reward, B::retry_next         borg::reward_kind, unsigned (see select/)
//   B::implementations               borg::type_list of implementation declarations
// An implementation declaration I has
//   I::name                          std::string_view
//   using type = ...                 the C++ type that implements it
//   I::children_declared             true when behaviors.config lists its children
//   I::children                      a boost::hana::tuple of child_declarations
#pragma once

#include <limits>
#include <string_view>

#include "borg/expr/named_condition.hpp"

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

/// `borg::declare_child<grab_object>("grab", {.object = "cup"}, precondition, true)`
template <class Behavior, class Precondition>
constexpr child_declaration<Behavior, Precondition> declare_child(
    std::string_view name, typename Behavior::params_type params, Precondition precondition,
    bool stop_on_exception = false) noexcept {
    return {name, params, precondition, stop_on_exception};
}

}  // namespace borg
