// borg/select/arm_stats.hpp - what a selector knows of one implementation.
#pragma once

#include <cmath>
#include <cstdint>

#include "borg/behavior_declaration.hpp"
#include "borg/select/outcome.hpp"

namespace borg::select {

/// Running mean and variance (Welford) of a series.
struct running_stats {
    std::uint64_t count = 0;
    double mean = 0;
    double m2 = 0;

    constexpr void add(double x) noexcept {
        ++count;
        const double d = x - mean;
        mean += d / static_cast<double>(count);
        m2 += d * (x - mean);
    }
    [[nodiscard]] double sd() const noexcept {
        return count > 1 ? std::sqrt(m2 / static_cast<double>(count - 1)) : 0.0;
    }
};

/// The record of one implementation: how often it ran, how often it
/// succeeded, the rewards it earned, and its durations (a failure counted
/// as the longest allowed duration).
struct arm_stats {
    std::uint64_t plays = 0;
    std::uint64_t successes = 0;
    double reward_sum = 0;
    running_stats durations{};

    [[nodiscard]] constexpr double mean_reward() const noexcept {
        return plays ? reward_sum / static_cast<double>(plays) : 0.0;
    }
};

/// The reward a bandit selector earns from one outcome, in [0, 1].
/// `success`: 1 for a success, 0 for a failure. `success_per_second`:
/// 1 - duration / longest for a success, 0 for a failure, where `longest` is
/// what a failure costs (the behavior's timeout): the mean reward is then
/// 1 - expected cost / longest, so the implementation with the lowest
/// expected time to a success, failures counted, earns the most.
[[nodiscard]] constexpr double reward_of(const outcome& o, reward_kind kind, double longest) noexcept {
    if (!o.success) return 0.0;
    if (kind == reward_kind::success) return 1.0;
    if (!(longest > 0)) return 1.0;
    const double r = 1.0 - o.duration / longest;
    return r < 0 ? 0.0 : (r > 1 ? 1.0 : r);
}

}  // namespace borg::select
