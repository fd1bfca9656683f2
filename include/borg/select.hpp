// borg/select.hpp - the selector of each behavior, as behaviors.config names it.
//
// Every start of a behavior picks one implementation through its selector;
// the executive reports each run's outcome: finished without the failed flag
// is a success, stopped with the flag a failure, stopped by the parent
// before either teaches nothing. See borg/select/policies.hpp for the
// policies and borg/select/persistence.hpp for saving what was learned.
#pragma once

#include <cstddef>
#include <cstdint>
#include <type_traits>

#include "borg/behavior_declaration.hpp"
#include "borg/select/outcome.hpp"
#include "borg/select/policies.hpp"
#include "borg/select/selector.hpp"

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

/// The selector of behavior B.
template <class Behavior>
struct selector_of {
    using type = select::selector<policy_of_t<Behavior::selector>, Behavior::implementations::size>;
    static type make(std::uint64_t seed) noexcept {
        return type{select::selector_settings{Behavior::reward, Behavior::timeout}, seed};
    }
};

template <class Behavior>
using selector_of_t = typename selector_of<Behavior>::type;

}  // namespace borg
