// borg/select/policies.hpp - how each selector chooses, given the stats.
//
// A policy has `std::size_t choose(const arms&, std::uint64_t excluded, splitmix64&)`
// returning an arm not in the `excluded` bit mask (bit i: implementation i),
// or N when every arm is excluded.
//   interval_estimation  the original BORG selector: each arm min_tries times in a
//                        shuffled order, then the lowest 95 % lower confidence bound of
//                        duration (mean - 1.96 sd / sqrt(n)); a failure counts as the
//                        longest allowed duration
//   ucb1                 Auer et al. 2002: each arm once, then the highest
//                        mean + sqrt(2 ln n / n_i)
//   thompson             Beta-Bernoulli Thompson sampling: the highest draw from
//                        Beta(1 + rewards, 1 + plays - rewards)
//   epsilon_greedy       Auer et al.'s epsilon_n-greedy: with probability
//                        min(1, c K / (d^2 n)) a uniform arm, else the best mean
//   round_robin, fixed   for tests and baselines
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>

#include "borg/select/arm_stats.hpp"
#include "borg/select/random.hpp"

namespace borg::select {

template <std::size_t N>
using arms = std::array<arm_stats, N>;

namespace detail {
constexpr bool allowed(std::uint64_t excluded, std::size_t i) noexcept { return ((excluded >> i) & 1u) == 0; }

/// The first allowed arm never played, or N.
template <std::size_t N>
constexpr std::size_t first_untried(const arms<N>& a, std::uint64_t excluded) noexcept {
    for (std::size_t i = 0; i != N; ++i)
        if (allowed(excluded, i) && a[i].plays == 0) return i;
    return N;
}

/// The allowed arm with the largest score(i) (ties: the lowest index), or N.
template <std::size_t N, class Score>
constexpr std::size_t best_by(std::uint64_t excluded, Score score) noexcept {
    std::size_t best = N;
    double best_score = -std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i != N; ++i) {
        if (!allowed(excluded, i)) continue;
        const double s = score(i);
        if (best == N || s > best_score) {
            best = i;
            best_score = s;
        }
    }
    return best;
}

/// A uniform allowed arm, or N.
template <std::size_t N>
constexpr std::size_t uniform_allowed(std::uint64_t excluded, splitmix64& rng) noexcept {
    std::size_t count = 0;
    for (std::size_t i = 0; i != N; ++i) count += allowed(excluded, i);
    if (count == 0) return N;
    std::size_t k = static_cast<std::size_t>(rng.below(count));
    for (std::size_t i = 0; i != N; ++i)
        if (allowed(excluded, i) && k-- == 0) return i;
    return N;
}

inline double standard_normal(splitmix64& rng) noexcept {
    // Marsaglia's polar method; the second value is dropped to keep no state.
    for (;;) {
        const double u = 2 * rng.uniform() - 1, v = 2 * rng.uniform() - 1;
        const double s = u * u + v * v;
        if (s > 0 && s < 1) return u * std::sqrt(-2 * std::log(s) / s);
    }
}

/// Gamma(shape, 1) by Marsaglia and Tsang (2000); shape > 0.
inline double gamma(double shape, splitmix64& rng) noexcept {
    if (shape < 1) {
        const double u = rng.uniform();
        return gamma(shape + 1, rng) * std::pow(u > 0 ? u : 0x1.0p-53, 1 / shape);
    }
    const double d = shape - 1.0 / 3, c = 1 / std::sqrt(9 * d);
    for (;;) {
        double x, v;
        do {
            x = standard_normal(rng);
            v = 1 + c * x;
        } while (v <= 0);
        v = v * v * v;
        const double u = rng.uniform();
        if (u < 1 - 0.0331 * x * x * x * x) return d * v;
        if (u > 0 && std::log(u) < 0.5 * x * x + d * (1 - v + std::log(v))) return d * v;
    }
}

inline double beta(double a, double b, splitmix64& rng) noexcept {
    const double x = gamma(a, rng), y = gamma(b, rng);
    return x + y > 0 ? x / (x + y) : 0.5;
}
}  // namespace detail

struct ucb1 {
    template <std::size_t N>
    std::size_t choose(const arms<N>& a, std::uint64_t excluded, splitmix64&) noexcept {
        if (const std::size_t u = detail::first_untried(a, excluded); u != N) return u;
        std::uint64_t total = 0;
        for (const auto& s : a) total += s.plays;
        const double log_total = std::log(static_cast<double>(total));
        return detail::best_by<N>(excluded, [&](std::size_t i) {
            return a[i].mean_reward() + std::sqrt(2 * log_total / static_cast<double>(a[i].plays));
        });
    }
};

struct thompson {
    template <std::size_t N>
    std::size_t choose(const arms<N>& a, std::uint64_t excluded, splitmix64& rng) noexcept {
        return detail::best_by<N>(excluded, [&](std::size_t i) {
            const double s = a[i].reward_sum;
            return detail::beta(1 + s, 1 + static_cast<double>(a[i].plays) - s, rng);
        });
    }
};

/// epsilon_n = min(1, c K / (d^2 n)): c = 0.15 and d = 0.1 by default (d is
/// a lower guess of the gap between the best and the next arm).
struct epsilon_greedy {
    double c = 0.15;
    double d = 0.1;

    template <std::size_t N>
    std::size_t choose(const arms<N>& a, std::uint64_t excluded, splitmix64& rng) noexcept {
        if (const std::size_t u = detail::first_untried(a, excluded); u != N) return u;
        std::uint64_t total = 0;
        for (const auto& s : a) total += s.plays;
        const double epsilon = c * static_cast<double>(N) / (d * d * static_cast<double>(total + 1));
        if (rng.uniform() < epsilon) return detail::uniform_allowed<N>(excluded, rng);
        return detail::best_by<N>(excluded, [&](std::size_t i) { return a[i].mean_reward(); });
    }
};

struct interval_estimation {
    static constexpr double z = 1.96;  // 95 %
    std::uint64_t min_tries = 5;
    /// The PRNG as it was when the first choice shuffled the order of the
    /// first tries: the order is drawn again from it at each choice (N
    /// draws, a rare path), rather than kept (up to 64 bytes).
    splitmix64 shuffle{};
    bool shuffled = false;

    /// mean - z sd / sqrt(n) of the durations; -infinity before the first run.
    static double lower_bound(const arm_stats& s) noexcept {
        if (s.durations.count == 0) return -std::numeric_limits<double>::infinity();
        return s.durations.mean - z * s.durations.sd() / std::sqrt(static_cast<double>(s.durations.count));
    }

    template <std::size_t N>
    std::size_t choose(const arms<N>& a, std::uint64_t excluded, splitmix64& rng) noexcept {
        static_assert(N <= 64);
        if (!shuffled) {
            shuffle = rng;
            std::array<std::uint8_t, N> drawn;
            shuffle_order(drawn, rng);  // the draws the order takes from rng, once
            shuffled = true;
        }
        std::array<std::uint8_t, N> order;
        splitmix64 again = shuffle;
        shuffle_order(order, again);
        for (std::size_t k = 0; k != N; ++k) {
            const std::size_t i = order[k];
            if (detail::allowed(excluded, i) && a[i].durations.count < min_tries) return i;
        }
        return detail::best_by<N>(excluded, [&](std::size_t i) { return -lower_bound(a[i]); });
    }

    /// A Fisher-Yates shuffle of 0..N-1 from rng.
    template <std::size_t N>
    static void shuffle_order(std::array<std::uint8_t, N>& order, splitmix64& rng) noexcept {
        for (std::size_t i = 0; i != N; ++i) order[i] = static_cast<std::uint8_t>(i);
        for (std::size_t i = N; i > 1; --i) {
            const std::size_t j = static_cast<std::size_t>(rng.below(i));
            const std::uint8_t t = order[i - 1];
            order[i - 1] = order[j];
            order[j] = t;
        }
    }
};

struct round_robin {
    std::size_t next = 0;
    template <std::size_t N>
    std::size_t choose(const arms<N>&, std::uint64_t excluded, splitmix64&) noexcept {
        for (std::size_t k = 0; k != N; ++k) {
            const std::size_t i = (next + k) % N;
            if (detail::allowed(excluded, i)) {
                next = (i + 1) % N;
                return i;
            }
        }
        return N;
    }
};

struct fixed {
    std::size_t choice = 0;
    template <std::size_t N>
    std::size_t choose(const arms<N>&, std::uint64_t excluded, splitmix64&) noexcept {
        if (choice < N && detail::allowed(excluded, choice)) return choice;
        for (std::size_t i = 0; i != N; ++i)
            if (detail::allowed(excluded, i)) return i;
        return N;
    }
};

}  // namespace borg::select
