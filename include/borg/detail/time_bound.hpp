// borg/detail/time_bound.hpp - "within a span of a time stamp" as one comparison.
//
// A timeout (now - start > timeout) compares a difference of times with a
// span. The start is set once and tested at every tick, so borg computes,
// at the start, the last moment that is still within the span:
//
//   now <= last_within(stamp, span)   exactly when   now - stamp <= span
//
// in double arithmetic, for every now: x - stamp does not decrease as x
// grows, so the times that pass are all the doubles up to one of them.
#pragma once

#include <bit>
#include <cstdint>
#include <limits>

#include "borg/attributes.hpp"
#include "borg/time.hpp"

namespace borg::detail {

/// The doubles in their order as unsigned integers (-inf lowest, +inf
/// highest, -0 and +0 next to each other; NaNs outside that range).
constexpr std::uint64_t ordered_bits(double x) noexcept {
    const auto bits = std::bit_cast<std::uint64_t>(x);
    return (bits >> 63) != 0 ? ~bits : bits | (std::uint64_t{1} << 63);
}
constexpr double from_ordered_bits(std::uint64_t k) noexcept {
    return std::bit_cast<double>((k >> 63) != 0 ? k & ~(std::uint64_t{1} << 63) : ~k);
}
/// The next double above / below x (x not NaN, and not +inf / -inf).
constexpr double next_up(double x) noexcept { return from_ordered_bits(ordered_bits(x) + 1); }
constexpr double next_down(double x) noexcept { return -next_up(-x); }

/// last_within in general: a search over the doubles (at most 2 x 64 steps).
BORG_COLD constexpr seconds last_within_search(seconds stamp, seconds span) noexcept {
    if (!(stamp > never)) return std::numeric_limits<double>::quiet_NaN();
    const auto passes = [stamp, span](std::uint64_t k) { return from_ordered_bits(k) - stamp <= span; };
    constexpr std::uint64_t lowest = ordered_bits(-std::numeric_limits<double>::infinity());  // passes
    constexpr std::uint64_t highest = ordered_bits(std::numeric_limits<double>::infinity());  // does not
    const std::uint64_t guess = ordered_bits(stamp + span);  // the answer or near it, mostly
    std::uint64_t lo = guess, hi = guess;                    // passes(lo), !passes(hi)
    if (passes(guess)) {
        for (std::uint64_t step = 1;; step *= 2) {
            hi = highest - lo > step ? lo + step : highest;
            if (!passes(hi)) break;
            lo = hi;
        }
    } else {
        for (std::uint64_t step = 1;; step *= 2) {
            lo = hi - lowest > step ? hi - step : lowest;
            if (passes(lo)) break;
            hi = lo;
        }
    }
    while (hi - lo > 1) {
        const std::uint64_t mid = lo + (hi - lo) / 2;
        (passes(mid) ? lo : hi) = mid;
    }
    return from_ordered_bits(lo);
}

/// last_within for a stamp from 0 to span (a clock that starts at 0): the
/// answer is a double or two from the rounded sum u = stamp + span (u is at
/// least span, so a step of one double at u moves x - stamp by about as
/// much as span's own spacing), found by stepping from u. u is positive, so
/// the doubles next to it are those whose bits are u's plus or minus one
/// (the largest finite double plus one is +infinity, which does not pass).
/// Other stamps, and a sum that overflows, go to the search. For a stamp
/// below span (what last_within gives it), so that a stamp of at least 0
/// means a positive span, and a finite sum a finite span.
BORG_INLINE constexpr seconds last_within_near(seconds stamp, seconds span) noexcept {
    if (!(stamp >= 0) || !(stamp + span < std::numeric_limits<double>::infinity())) return last_within_search(stamp, span);
    auto bits = std::bit_cast<std::uint64_t>(stamp + span);
    while (!(std::bit_cast<double>(bits) - stamp <= span)) --bits;  // stops at span at the latest
    while (std::bit_cast<double>(bits + 1) - stamp <= span) ++bits;
    return std::bit_cast<double>(bits);
}

/// The largest double t with t - stamp <= span (span positive and finite),
/// so that `now <= last_within(stamp, span)` is `now - stamp <= span`. NaN,
/// which no time reaches, when stamp is NaN or -infinity (nothing passes).
///
/// Inline, the usual cases. A stamp of at least `span`: then x - stamp is
/// exact for every x in [stamp, 2 stamp] (Sterbenz), so the answer is
/// stamp + span rounded down: the rounded sum u, or the double below it when
/// u - stamp shows the sum was rounded up (u > 0, so that double's bits are
/// u's minus one; u = +inf gives the largest double, as it must).
BORG_INLINE constexpr seconds last_within(seconds stamp, seconds span) noexcept {
    if (stamp >= span) {
        const double u = stamp + span;
        return u - stamp <= span ? u : std::bit_cast<double>(std::bit_cast<std::uint64_t>(u) - 1);
    }
    return last_within_near(stamp, span);  // a stamp from 0 to span (a clock that starts at 0), inline too
}

}  // namespace borg::detail
