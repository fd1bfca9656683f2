// borg/select/selector.hpp - a selector: the stats of N implementations, a
// policy that chooses among them, and a seeded PRNG. Allocation-free.
//
//   borg::select::selector<borg::select::ucb1, 3> s{{borg::reward_kind::success, 10.0}, seed};
//   s.record(s.choose(), {true, 2.5});
//
// Its settings are an argument, or, for a graph's selectors, a constant of
// the behavior (Fixed::value, see borg/select.hpp): then the selector keeps
// none of them. It keeps the longest success only when a failure's duration
// depends on it (no timeout), and a policy and a PRNG only with more than
// one implementation to choose from.
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <type_traits>

#include "borg/behavior_declaration.hpp"
#include "borg/attributes.hpp"
#include "borg/select/arm_stats.hpp"
#include "borg/select/outcome.hpp"
#include "borg/select/policies.hpp"
#include "borg/select/random.hpp"

namespace borg::select {

/// How a behavior's selector is set up (from behaviors.config).
struct selector_settings {
    reward_kind reward = reward_kind::success;
    /// The duration a failure counts as: the behavior's timeout; without one,
    /// twice the longest duration seen so far.
    double max_duration = std::numeric_limits<double>::infinity();
};

/// The settings a selector is given as an argument (Fixed of selector).
struct settings_argument {};

template <class Policy, std::size_t N, class Fixed = settings_argument>
class selector {
    static_assert(N > 0 && N <= 64, "borg select: a behavior has from 1 to 64 implementations");
    static constexpr bool settings_fixed = !std::is_same_v<Fixed, settings_argument>;
    /// Whether a failure's duration depends on the longest success seen.
    static constexpr bool keeps_longest = [] {
        if constexpr (settings_fixed) return !std::isfinite(Fixed::value.max_duration);
        else return true;
    }();

public:
    using policy_type = Policy;
    static constexpr std::size_t size = N;
    static constexpr std::size_t none = N;

    explicit selector(selector_settings settings = {}, std::uint64_t seed = 1, Policy policy = {}) noexcept
        requires(!settings_fixed)
        : settings_(settings), policy_(policy), rng_(seed) {}
    /// A selector with the settings Fixed::value.
    explicit selector(std::uint64_t seed = 1, Policy policy = {}) noexcept
        requires settings_fixed
        : policy_(policy), rng_(seed) {}

    /// The implementation to start: not in `excluded` (bit i: implementation i), or `none`.
    /// With one implementation there is nothing to choose: no policy runs.
    BORG_COLD std::size_t choose(std::uint64_t excluded = 0) noexcept {
        if constexpr (N == 1) return (excluded & 1) != 0 ? none : 0;
        else return policy_.choose(arms_, excluded, rng_);
    }

    /// What a run of implementation i taught.
    BORG_COLD void record(std::size_t i, const outcome& o) noexcept {
        if (i >= N || !(o.duration >= 0) || !std::isfinite(o.duration)) return;  // a clock gone wrong teaches nothing
        arm_stats& a = arms_[i];
        ++a.plays;
        if (o.success) {
            ++a.successes;
            if constexpr (keeps_longest)
                if (o.duration > longest_.value) longest_.value = o.duration;
        }
        const double longest = failure_duration(o.duration);
        a.reward_sum += reward_of(o, settings().reward, longest);
        a.durations.add(o.success ? o.duration : longest);
    }

    [[nodiscard]] const arm_stats& stats(std::size_t i) const noexcept { return arms_[i]; }
    [[nodiscard]] const arms<N>& all_stats() const noexcept { return arms_; }
    void set_stats(std::size_t i, const arm_stats& s) noexcept {
        if (i < N) arms_[i] = s;
    }
    /// Back to priors: nothing learned.
    void reset() noexcept {
        arms_ = {};
        if constexpr (keeps_longest) longest_.value = 0;
    }
    [[nodiscard]] Policy& policy() noexcept
        requires(N > 1)
    {
        return policy_;
    }
    [[nodiscard]] const selector_settings& settings() const noexcept {
        if constexpr (settings_fixed) return Fixed::value;
        else return settings_;
    }

private:
    double failure_duration(double d) const noexcept {
        if constexpr (keeps_longest) {
            if (std::isfinite(settings().max_duration)) return settings().max_duration;
            const double seen = longest_.value > d ? longest_.value : d;
            return seen > 0 ? 2 * seen : 1.0;
        } else {
            (void)d;
            return settings().max_duration;
        }
    }

    /// What a selector of one implementation does not need: no room taken.
    template <int Which>  // two distinct empty types, so that both take no room
    struct nothing {
        constexpr nothing() noexcept = default;
        template <class T>
        constexpr explicit nothing(const T&) noexcept {}
    };

    struct longest_success {
        double value = 0;
    };

    [[no_unique_address]] std::conditional_t<settings_fixed, nothing<2>, selector_settings> settings_;
    [[no_unique_address]] std::conditional_t<(N > 1), Policy, nothing<0>> policy_;
    [[no_unique_address]] std::conditional_t<(N > 1), splitmix64, nothing<1>> rng_;
    [[no_unique_address]] std::conditional_t<keeps_longest, longest_success, nothing<3>> longest_{};
    arms<N> arms_{};
};

}  // namespace borg::select
