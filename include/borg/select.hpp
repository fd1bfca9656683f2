// borg/select.hpp - the selector of each behavior, as behaviors.config names it.
//
// Every start of a behavior picks one implementation through its selector;
// the executive reports each run's outcome: finished without the failed flag
// is a success, stopped with the flag a failure, stopped by the parent
// before either teaches nothing. See borg/select/policies.hpp for the
// policies and borg/select/persistence.hpp for saving what was learned.
#pragma once

#include <bit>
#include <cstddef>
#include <cstdint>
#include <type_traits>
#include <utility>

#include "borg/behavior_declaration.hpp"
#include "borg/select/outcome.hpp"
#include "borg/select/policies.hpp"
#include "borg/select/selector.hpp"
#include "borg/type_list.hpp"

namespace borg {

namespace detail {
template <selector_kind Kind>
struct policy_of;
template <>
struct policy_of<selector_kind::interval_estimation> {
    using type = select::interval_estimation;
};
template <>
struct policy_of<selector_kind::ucb1> {
    using type = select::ucb1;
};
template <>
struct policy_of<selector_kind::thompson> {
    using type = select::thompson;
};
template <>
struct policy_of<selector_kind::epsilon_greedy> {
    using type = select::epsilon_greedy;
};
template <>
struct policy_of<selector_kind::round_robin> {
    using type = select::round_robin;
};
template <>
struct policy_of<selector_kind::fixed> {
    using type = select::fixed;
};
}  // namespace detail

/// The policy type of a selector kind.
template <selector_kind Kind>
using policy_of_t = typename detail::policy_of<Kind>::type;

/// Selector settings as constants of a type: a selector given them keeps
/// none of them. Named by their values, not by a behavior, so that the
/// behaviors of a graph whose selectors are alike (same policy, number of
/// implementations, reward and timeout) share one selector type, and its
/// choose and record are compiled once for all of them.
/// (The timeout as its bits: clang 14 takes no double as a template argument.)
template <reward_kind Reward, std::uint64_t TimeoutBits>
struct fixed_selector_settings {
    static constexpr select::selector_settings value{Reward, std::bit_cast<double>(TimeoutBits)};
};

/// The settings of behavior B's selector, constants of B.
template <class Behavior>
using selector_settings_of =
    fixed_selector_settings<Behavior::reward, std::bit_cast<std::uint64_t>(static_cast<double>(Behavior::timeout))>;

/// The selector of behavior B.
template <class Behavior>
struct selector_of {
    using type = select::selector<policy_of_t<Behavior::selector>, Behavior::implementations::size,
                                  selector_settings_of<Behavior>>;
    static type make(std::uint64_t seed) noexcept { return type{seed}; }
};

template <class Behavior>
using selector_of_t = typename selector_of<Behavior>::type;

/// The selector of behavior B inside a graph's selector_slots.
template <class Behavior>
struct selector_slot {
    selector_of_t<Behavior> selector;
};

namespace detail {
template <class Indices, class... B>
struct selector_slots_of;
template <std::size_t... K, class... B>
struct selector_slots_of<std::index_sequence<K...>, B...> : selector_slot<B>... {
    explicit selector_slots_of(std::uint64_t seed) noexcept
        : selector_slot<B>{selector_of<B>::make(seed + 0x9E3779B97F4A7C15ull * (K + 1))}... {}
};
template <class List>
struct selector_slots;
template <class... B>
struct selector_slots<type_list<B...>> {
    using type = selector_slots_of<std::index_sequence_for<B...>, B...>;
};
}  // namespace detail

/// One selector per behavior of Behaviors (distinct types), each seeded
/// from `seed` and its position. Found by its behavior's type:
/// static_cast<selector_slot<B>&>(slots).selector. A flat struct, so that
/// reaching one selector costs the same in a graph of 1000 behaviors as in
/// one of 3 (a tuple's get<I> would carry all 1000 types in each use).
template <class Behaviors>
using selector_slots = typename detail::selector_slots<Behaviors>::type;

}  // namespace borg
