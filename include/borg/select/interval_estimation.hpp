// borg/select/interval_estimation.hpp - the original BORG selector
// ("behavior based interval estimation"), on time to finish.
//
// Each implementation is first tried min_tries times, in a shuffled order.
// After that the one with the lowest 95 % lower confidence bound of its
// duration, mean - 1.96 sd / sqrt(n), is chosen: short and uncertain first.
// A failure counts as the longest allowed duration (the behavior's
// timeout; without one, twice the longest duration seen so far).
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "borg/select/outcome.hpp"
#include "borg/select/random.hpp"

namespace borg::select {

/// Running mean and variance (Welford) of one implementation's durations.
struct duration_stats {
    std::uint64_t runs = 0;
    std::uint64_t successes = 0;
    double mean = 0;
    double m2 = 0;

    constexpr void add(double x) noexcept {
        ++runs;
        const double d = x - mean;
        mean += d / static_cast<double>(runs);
        m2 += d * (x - mean);
    }
    [[nodiscard]] double sd() const noexcept { return runs > 1 ? std::sqrt(m2 / static_cast<double>(runs - 1)) : 0.0; }
};

template <std::size_t N>
class interval_estimation {
    static_assert(N > 0);

public:
    static constexpr double z = 1.96;

    explicit interval_estimation(double max_duration = INFINITY, std::uint64_t seed = 1,
                                 std::uint64_t min_tries = 5) noexcept
        : max_duration_(max_duration), min_tries_(min_tries), rng_(seed) {
        for (std::size_t i = 0; i != N; ++i) order_[i] = i;
        for (std::size_t i = N; i > 1; --i) {
            const std::size_t j = static_cast<std::size_t>(rng_.below(i));
            const std::size_t t = order_[i - 1];
            order_[i - 1] = order_[j];
            order_[j] = t;
        }
    }

    std::size_t choose() noexcept {
        for (std::size_t k = 0; k != N; ++k)
            if (stats_[order_[k]].runs < min_tries_) return order_[k];
        std::size_t best = 0;
        double best_bound = INFINITY;
        for (std::size_t i = 0; i != N; ++i) {
            const double b = lower_bound(i);
            if (b < best_bound) {
                best_bound = b;
                best = i;
            }
        }
        return best;
    }

    void record(std::size_t i, const outcome& o) noexcept {
        if (i >= N || !(o.duration >= 0)) return;
        if (o.success) {
            ++stats_[i].successes;
            if (o.duration > longest_) longest_ = o.duration;
            stats_[i].add(o.duration);
        } else {
            stats_[i].add(failure_duration(o.duration));
        }
    }

    /// mean - z sd / sqrt(n); -infinity before the first run.
    [[nodiscard]] double lower_bound(std::size_t i) const noexcept {
        const auto& s = stats_[i];
        if (s.runs == 0) return -INFINITY;
        return s.mean - z * s.sd() / std::sqrt(static_cast<double>(s.runs));
    }
    [[nodiscard]] const duration_stats& stats(std::size_t i) const noexcept { return stats_[i]; }

private:
    double failure_duration(double d) const noexcept {
        if (std::isfinite(max_duration_)) return max_duration_;
        const double seen = longest_ > d ? longest_ : d;
        return seen > 0 ? 2 * seen : 1.0;
    }

    double max_duration_;
    std::uint64_t min_tries_;
    splitmix64 rng_;
    double longest_ = 0;
    std::array<std::size_t, N> order_{};
    std::array<duration_stats, N> stats_{};
};

}  // namespace borg::select
