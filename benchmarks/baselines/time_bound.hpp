// benchmarks/baselines/time_bound.hpp - "now - stamp <= span" as one comparison
// with a bound computed once, for the hand-written baselines of borg-bench.
//
// A fact written at `stamp` is fresh at `now` when now - stamp <= span (in
// double arithmetic, as borg's memory evaluates it at every read). The
// difference x - stamp never decreases as x grows, so the times that pass
// are all the doubles up to one of them: last_within(stamp, span). A
// baseline computes it when the fact is written (or an instance starts) and
// tests `now <= bound` at each tick: the same answer for every now.
#pragma once

#include <bit>
#include <cstdint>
#include <limits>

namespace borg_baselines {

/// A bound no time reaches (a fact never written, a condition that does not hold).
inline constexpr double never = -std::numeric_limits<double>::infinity();
/// A bound every time is within (no deadline to come).
inline constexpr double forever = std::numeric_limits<double>::infinity();

namespace detail {
/// The doubles as unsigned integers in the same order (-inf lowest, +inf highest).
inline std::uint64_t order_key(double x) noexcept {
    const auto b = std::bit_cast<std::uint64_t>(x);
    return (b >> 63) != 0 ? ~b : b | (std::uint64_t{1} << 63);
}
inline double from_order_key(std::uint64_t k) noexcept {
    return std::bit_cast<double>((k >> 63) != 0 ? k & ~(std::uint64_t{1} << 63) : ~k);
}
/// The largest double t with t - stamp <= span, by bisection over all doubles (stamp finite).
inline double last_within_bisect(double stamp, double span) noexcept {
    std::uint64_t lo = order_key(-std::numeric_limits<double>::infinity());  // -inf - stamp <= span
    std::uint64_t hi = order_key(std::numeric_limits<double>::infinity());   // +inf - stamp > span
    while (hi - lo > 1) {
        const std::uint64_t mid = lo + (hi - lo) / 2;
        (from_order_key(mid) - stamp <= span ? lo : hi) = mid;
    }
    return from_order_key(lo);
}
}  // namespace detail

/// The largest double t with t - stamp <= span (span > 0 and finite): `now <=
/// last_within(stamp, span)` is exactly `now - stamp <= span`, for every now.
/// Mostly the rounded sum or the double next to it; where the doubles are
/// denser than that (a stamp near -span, where t is near 0), a bisection.
/// A NaN stamp gives NaN and a stamp of -inf gives -inf, which no time is
/// within; a stamp of +inf the largest double.
inline double last_within(double stamp, double span) noexcept {
    if (!(stamp > -std::numeric_limits<double>::infinity())) return stamp;  // NaN, -inf
    if (stamp == std::numeric_limits<double>::infinity()) return std::numeric_limits<double>::max();
    const double t = stamp + span;
    const auto within = [&](double x) { return x - stamp <= span; };
    if (t > 0 && t < std::numeric_limits<double>::infinity()) {
        const double up = std::bit_cast<double>(std::bit_cast<std::uint64_t>(t) + 1);
        const double down = std::bit_cast<double>(std::bit_cast<std::uint64_t>(t) - 1);
        if (within(t)) {
            if (!within(up)) return t;
        } else if (within(down)) {
            return down;
        }
    }
    return detail::last_within_bisect(stamp, span);
}

}  // namespace borg_baselines
