// borg/select/selector.hpp - a selector: the stats of N implementations, a
// policy that chooses among them, and a seeded PRNG. Allocation-free.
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

template <class Policy, std::size_t N>
class selector {
    static_assert(N > 0 && N <= 64, "borg select: a behavior has from 1 to 64 implementations");

public:
    using policy_type = Policy;
    static constexpr std::size_t size = N;
    static constexpr std::size_t none = N;

    explicit selector(selector_settings settings = {}, std::uint64_t seed = 1, Policy policy = {}) noexcept
        : settings_(settings), policy_(policy), rng_(seed) {}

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
            if (o.duration > longest_) longest_ = o.duration;
        }
        const double longest = failure_duration(o.duration);
        a.reward_sum += reward_of(o, settings_.reward, longest);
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
        longest_ = 0;
    }
    [[nodiscard]] Policy& policy() noexcept
        requires(N > 1)
    {
        return policy_;
    }
    [[nodiscard]] const selector_settings& settings() const noexcept { return settings_; }

private:
    double failure_duration(double d) const noexcept {
        if (std::isfinite(settings_.max_duration)) return settings_.max_duration;
        const double seen = longest_ > d ? longest_ : d;
        return seen > 0 ? 2 * seen : 1.0;
    }

    /// What a selector of one implementation does not need: no room taken.
    template <int Which>  // two distinct empty types, so that both take no room
    struct nothing {
        constexpr nothing() noexcept = default;
        template <class T>
        constexpr explicit nothing(const T&) noexcept {}
    };

    selector_settings settings_;
    [[no_unique_address]] std::conditional_t<(N > 1), Policy, nothing<0>> policy_;
    [[no_unique_address]] std::conditional_t<(N > 1), splitmix64, nothing<1>> rng_;
    double longest_ = 0;
    arms<N> arms_{};
};

}  // namespace borg::select
