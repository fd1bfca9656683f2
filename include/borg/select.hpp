// borg/select.hpp - the selector of each behavior, as behaviors.config names it.
//
// A selector has `std::size_t choose()` (the index of the implementation to
// start) and `void record(std::size_t implementation, const outcome&)`.
#pragma once

#include <cstddef>
#include <cstdint>
#include <type_traits>

#include "borg/behavior_declaration.hpp"
#include "borg/select/fixed.hpp"
#include "borg/select/interval_estimation.hpp"
#include "borg/select/outcome.hpp"
#include "borg/select/round_robin.hpp"

namespace borg {

namespace detail {
template <selector_kind Kind>
inline constexpr bool selector_available_v = Kind == selector_kind::interval_estimation ||
                                             Kind == selector_kind::round_robin || Kind == selector_kind::fixed;
}  // namespace detail

/// The selector type of behavior B.
template <class Behavior, std::size_t N = Behavior::implementations::size>
struct selector_of {
    static_assert(detail::selector_available_v<Behavior::selector>,
                  "borg select: this selector is not available in this version of borg; use selector = "
                  "\"interval_estimation\", \"round_robin\" or \"fixed\" in behaviors.config");
    using type = std::conditional_t<
        Behavior::selector == selector_kind::fixed, select::fixed<N>,
        std::conditional_t<Behavior::selector == selector_kind::round_robin, select::round_robin<N>,
                           select::interval_estimation<N>>>;
    /// A new selector for Behavior (seeded by `seed` where it draws random numbers).
    static type make(std::uint64_t seed) noexcept {
        if constexpr (std::is_same_v<type, select::interval_estimation<N>>) return type{Behavior::timeout, seed};
        else return type{};
    }
};

template <class Behavior>
using selector_of_t = typename selector_of<Behavior>::type;

}  // namespace borg
