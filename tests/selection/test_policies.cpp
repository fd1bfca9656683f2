// The selectors on their own, against simulated Bernoulli arms: each plays
// an arm, the arm succeeds with its probability (drawn from a seeded
// SplitMix64 of the test's own), and the selector records the outcome.
// Every run is deterministic.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <numbers>
#include <set>
#include <vector>

#include <borg/select/policies.hpp>
#include <borg/select/selector.hpp>

#include <doctest/doctest.h>

namespace bs = borg::select;

namespace {

/// What a run of n plays did.
struct run_result {
    std::vector<std::size_t> choices;
    double pseudo_regret = 0;  // sum over plays of (best p - p of the arm played)
    /// How often `arm` was played among choices [from, to).
    [[nodiscard]] std::size_t count(std::size_t arm, std::size_t from, std::size_t to) const {
        return static_cast<std::size_t>(std::count(choices.begin() + static_cast<std::ptrdiff_t>(from),
                                                   choices.begin() + static_cast<std::ptrdiff_t>(to), arm));
    }
};

/// n plays of `s` on Bernoulli arms with success probabilities p; a success of
/// arm i takes duration[i] seconds, a failure too (the selector counts it as it likes).
template <class Policy, std::size_t N>
run_result play(bs::selector<Policy, N>& s, const std::array<double, N>& p, std::size_t n, std::uint64_t seed,
                std::array<double, N> duration = [] {
                    std::array<double, N> d{};
                    d.fill(1.0);
                    return d;
                }()) {
    bs::splitmix64 world{seed};
    const double best = *std::max_element(p.begin(), p.end());
    run_result r;
    r.choices.reserve(n);
    for (std::size_t k = 0; k != n; ++k) {
        const std::size_t i = s.choose();
        REQUIRE(i < N);
        r.choices.push_back(i);
        r.pseudo_regret += best - p[i];
        s.record(i, {world.uniform() < p[i], duration[i]});
    }
    return r;
}

/// Auer, Cesa-Bianchi and Fischer 2002, theorem 1: the expected regret of
/// UCB1 after n plays is at most sum over suboptimal arms of 8 ln n / delta_i,
/// plus (1 + pi^2/3) times the sum of the deltas.
template <std::size_t N>
double ucb1_bound(const std::array<double, N>& p, std::size_t n) {
    const double best = *std::max_element(p.begin(), p.end());
    double sum_log = 0, sum_delta = 0;
    for (double pi : p) {
        const double delta = best - pi;
        if (delta <= 0) continue;
        sum_log += 8 * std::log(static_cast<double>(n)) / delta;
        sum_delta += delta;
    }
    return sum_log + (1 + std::numbers::pi * std::numbers::pi / 3) * sum_delta;
}

constexpr std::array<double, 2> two_arms{0.6, 0.9};  // the better arm second: ties go to the lowest index
constexpr std::array<double, 10> ten_arms{0.5, 0.45, 0.6, 0.3, 0.9, 0.2, 0.75, 0.1, 0.0, 0.85};

/// A failure counts as 10 s for interval estimation (the behavior's timeout).
constexpr bs::selector_settings timeout_10{borg::reward_kind::success, 10.0};

}  // namespace

TEST_CASE("UCB1's pseudo-regret stays below the finite-time bound of Auer et al. (2 and 10 arms)") {
    constexpr std::size_t n = 20000;
    for (std::uint64_t seed : {1u, 2u, 3u, 4u, 5u}) {
        CAPTURE(seed);
        bs::selector<bs::ucb1, 2> two{{}, seed};
        const run_result r2 = play(two, two_arms, n, seed * 7919);
        CHECK(r2.pseudo_regret < ucb1_bound(two_arms, n));
        MESSAGE("2 arms: regret " << r2.pseudo_regret << " < bound " << ucb1_bound(two_arms, n));

        bs::selector<bs::ucb1, 10> ten{{}, seed};
        const run_result r10 = play(ten, ten_arms, n, seed * 104729);
        CHECK(r10.pseudo_regret < ucb1_bound(ten_arms, n));
        MESSAGE("10 arms: regret " << r10.pseudo_regret << " < bound " << ucb1_bound(ten_arms, n));
        // and it is sublinear: the second half costs less than the first
        double first = 0, second = 0;
        for (std::size_t k = 0; k != n; ++k) (k < n / 2 ? first : second) += 0.9 - ten_arms[r10.choices[k]];
        CHECK(second < first);
    }
}

TEST_CASE_TEMPLATE("a learning selector plays the better arm most of the time by the end", Policy, bs::ucb1,
                   bs::thompson, bs::epsilon_greedy, bs::interval_estimation) {
    constexpr std::size_t n = 20000;
    for (std::uint64_t seed : {11u, 12u, 13u}) {
        CAPTURE(seed);
        {
            bs::selector<Policy, 2> s{timeout_10, seed};
            const run_result r = play(s, two_arms, n, seed + 1000);
            const double share = static_cast<double>(r.count(1, n / 2, n)) / static_cast<double>(n / 2);
            INFO("2 arms (0.6, 0.9): the better arm in " << share * 100 << " % of the last half");
            CHECK(share > 0.8);
            CHECK(s.stats(0).plays + s.stats(1).plays == n);
        }
        {
            // five arms, the best (0.9) in the middle, the next best 0.2 below it
            constexpr std::array<double, 5> five{0.5, 0.7, 0.9, 0.3, 0.6};
            bs::selector<Policy, 5> s{timeout_10, seed};
            const run_result r = play(s, five, n, seed + 2000);
            const double share = static_cast<double>(r.count(2, n / 2, n)) / static_cast<double>(n / 2);
            INFO("5 arms: the best in " << share * 100 << " % of the last half");
            CHECK(share > 0.8);
        }
    }
}

TEST_CASE("UCB1 starves no arm: every arm is played, a number of times that grows like log n") {
    bs::selector<bs::ucb1, 10> s{{}, 3};
    bs::splitmix64 world{99};
    std::size_t previous_min = 0;
    std::size_t played = 0;
    for (std::size_t checkpoint : {100u, 1000u, 10000u, 20000u}) {
        for (; played != checkpoint; ++played) {
            const std::size_t i = s.choose();
            s.record(i, {world.uniform() < ten_arms[i], 1.0});
        }
        std::size_t min_plays = SIZE_MAX;
        for (std::size_t i = 0; i != 10; ++i) min_plays = std::min<std::size_t>(min_plays, s.stats(i).plays);
        CAPTURE(checkpoint);
        CAPTURE(min_plays);
        // the arm that never succeeds (p = 0) is still played while sqrt(2 ln n / n_i) beats the best
        // index (at most 2): at least ln n / 2 times, about 2 ln n / 0.9^2 in the long run
        const double log_n = std::log(static_cast<double>(checkpoint));
        CHECK(static_cast<double>(min_plays) >= log_n / 2);
        if (checkpoint >= 1000) CHECK(static_cast<double>(min_plays) >= log_n);
        CHECK(static_cast<double>(min_plays) <= 4 * log_n);  // and not much more
        CHECK(min_plays >= previous_min);
        if (checkpoint >= 1000) CHECK(min_plays > previous_min);
        previous_min = min_plays;
    }
    CHECK(s.stats(8).plays > 0);
    CHECK(s.stats(8).successes == 0);
}

TEST_CASE("round_robin takes each arm in turn, skipping excluded ones") {
    bs::selector<bs::round_robin, 3> s;
    std::vector<std::size_t> got;
    for (int k = 0; k != 7; ++k) got.push_back(s.choose());
    CHECK(got == std::vector<std::size_t>{0, 1, 2, 0, 1, 2, 0});
    // outcomes do not change it
    s.record(1, {false, 1.0});
    s.record(2, {true, 1.0});
    CHECK(s.choose() == 1);
    CHECK(s.choose() == 2);
    // excluded arms are skipped; the turn goes on after the one chosen
    CHECK(s.choose(0b001) == 1);
    CHECK(s.choose(0b010) == 2);
    CHECK(s.choose(0b100) == 0);
    CHECK(s.choose(0b011) == 2);
    CHECK(s.choose(0b111) == 3);
    CHECK(s.choose() == 0);
}

TEST_CASE("fixed keeps its choice whatever the outcomes, and falls back to the first allowed arm") {
    bs::selector<bs::fixed, 3> s;
    bs::splitmix64 world{5};
    for (int k = 0; k != 50; ++k) {
        REQUIRE(s.choose() == 0);
        s.record(0, {false, 1.0});  // always failing does not move it
        s.record(2, {world.uniform() < 0.99, 0.5});
    }
    s.policy().choice = 2;
    for (int k = 0; k != 10; ++k) CHECK(s.choose() == 2);
    CHECK(s.choose(0b100) == 0);
    CHECK(s.choose(0b101) == 1);
    CHECK(s.choose(0b111) == 3);
    s.policy().choice = 7;  // beyond the arms
    CHECK(s.choose() == 0);
    CHECK(s.choose(0b001) == 1);
}

TEST_CASE_TEMPLATE("choose(excluded) never returns an excluded arm, and N when every arm is excluded", Policy,
                   bs::ucb1, bs::thompson, bs::epsilon_greedy, bs::interval_estimation, bs::round_robin,
                   bs::fixed) {
    auto check = [](auto s, std::uint64_t seed) {
        constexpr std::size_t N = decltype(s)::size;
        constexpr std::uint64_t all = N == 64 ? ~std::uint64_t{0} : (std::uint64_t{1} << N) - 1;
        bs::splitmix64 world{seed};
        for (int k = 0; k != 3000; ++k) {
            // sparse and dense masks, some with bits above N set
            std::uint64_t mask = world.next();
            if (k % 3 == 0) mask &= world.next();
            if (k % 3 == 1) mask |= world.next();
            if (k % 17 == 0) mask = 0;
            if (k % 19 == 0) mask = all;
            if (k % 23 == 0) mask = ~std::uint64_t{0};
            const std::size_t i = s.choose(mask);
            CAPTURE(k);
            CAPTURE(mask);
            if ((mask & all) == all) {
                CHECK(i == N);
                continue;
            }
            REQUIRE(i < N);
            CHECK(((mask >> i) & 1u) == 0);
            s.record(i, {world.uniform() < 0.5, world.uniform() * 3});
        }
        CHECK(s.choose(all) == N);
        CHECK(s.choose(~std::uint64_t{0}) == N);
    };
    check(bs::selector<Policy, 1>{timeout_10, 1}, 1);
    check(bs::selector<Policy, 3>{timeout_10, 2}, 2);
    check(bs::selector<Policy, 3>{{}, 3}, 3);
    check(bs::selector<Policy, 64>{timeout_10, 4}, 4);
}

TEST_CASE("reward kinds: success counts successes; success_per_second prefers the faster of equally reliable arms") {
    // success_per_second: 1 - duration / longest for a success (longest: what a failure costs), 0 for a failure
    CHECK(bs::reward_of({true, 3.0}, borg::reward_kind::success, 10.0) == 1.0);
    CHECK(bs::reward_of({false, 3.0}, borg::reward_kind::success, 10.0) == 0.0);
    CHECK(bs::reward_of({true, 2.5}, borg::reward_kind::success_per_second, 10.0) == 0.75);
    CHECK(bs::reward_of({true, 0.0}, borg::reward_kind::success_per_second, 10.0) == 1.0);
    CHECK(bs::reward_of({true, 20.0}, borg::reward_kind::success_per_second, 10.0) == 0.0);
    CHECK(bs::reward_of({false, 0.5}, borg::reward_kind::success_per_second, 10.0) == 0.0);

    constexpr std::array<double, 2> equally_reliable{0.8, 0.8};
    constexpr std::array<double, 2> slow_then_fast{3.0, 1.0};
    constexpr std::size_t n = 4000;
    auto faster_share = [&](auto s) {
        const run_result r = play(s, equally_reliable, n, 77, slow_then_fast);
        return static_cast<double>(r.count(1, n / 2, n)) / static_cast<double>(n / 2);
    };
    constexpr bs::selector_settings per_second{borg::reward_kind::success_per_second, 10.0};
    constexpr bs::selector_settings per_second_no_timeout{borg::reward_kind::success_per_second};
    for (auto settings : {per_second, per_second_no_timeout}) {
        CAPTURE(settings.max_duration);
        CHECK(faster_share(bs::selector<bs::ucb1, 2>{settings, 1}) > 0.8);
        CHECK(faster_share(bs::selector<bs::thompson, 2>{settings, 1}) > 0.8);
        CHECK(faster_share(bs::selector<bs::epsilon_greedy, 2>{settings, 1}) > 0.8);
    }

    // the stats keep both: successes, and the reward of the kind
    bs::selector<bs::ucb1, 2> counted{{borg::reward_kind::success, 4.0}, 1};
    bs::selector<bs::ucb1, 2> timed{{borg::reward_kind::success_per_second, 4.0}, 1};
    for (bs::outcome o : {bs::outcome{true, 1.0}, bs::outcome{false, 2.0}, bs::outcome{true, 3.0}}) {
        counted.record(0, o);
        timed.record(0, o);
    }
    CHECK(counted.stats(0).successes == 2);
    CHECK(counted.stats(0).reward_sum == 2.0);
    CHECK(timed.stats(0).successes == 2);
    CHECK(timed.stats(0).reward_sum == 0.75 + 0.25);
    CHECK(timed.stats(0).plays == 3);
}

TEST_CASE("interval estimation: min_tries of each arm first, in a shuffled order, then the shorter duration") {
    std::set<std::size_t> first_arms;
    for (std::uint64_t seed = 1; seed != 21; ++seed) {
        CAPTURE(seed);
        bs::selector<bs::interval_estimation, 3> s{timeout_10, seed};
        REQUIRE(s.policy().min_tries == 5);
        bs::splitmix64 world{seed};
        // the first 15 choices: three runs of five, one per arm, whatever the outcomes
        std::vector<std::size_t> got;
        for (int k = 0; k != 15; ++k) {
            got.push_back(s.choose());
            s.record(got.back(), {world.uniform() < 0.5, 1.0 + world.uniform()});
        }
        std::set<std::size_t> runs;
        for (std::size_t r = 0; r != 3; ++r) {
            for (std::size_t k = 1; k != 5; ++k) CHECK(got[r * 5 + k] == got[r * 5]);
            runs.insert(got[r * 5]);
        }
        CHECK(runs.size() == 3);
        first_arms.insert(got[0]);
        for (std::size_t i = 0; i != 3; ++i) CHECK(s.stats(i).durations.count == 5);
    }
    CHECK(first_arms.size() > 1);  // the order is shuffled, not always arm 0 first

    // then the lowest lower bound of duration: always-successful arms of 2 s, 1 s and 3 s (a little noise)
    bs::selector<bs::interval_estimation, 3> s{timeout_10, 7};
    bs::splitmix64 world{8};
    constexpr std::array<double, 3> seconds{2.0, 1.0, 3.0};
    std::size_t fastest = 0;
    for (int k = 0; k != 500; ++k) {
        const std::size_t i = s.choose();
        if (k >= 15 && i == 1) ++fastest;
        s.record(i, {true, seconds[i] + 0.2 * world.uniform()});
    }
    CHECK(fastest > 470);

    // an arm excluded while others still need their tries: the next one needing them
    bs::selector<bs::interval_estimation, 3> fresh{timeout_10, 7};
    const std::size_t first = fresh.choose();
    const std::size_t other = fresh.choose(std::uint64_t{1} << first);
    CHECK(other != first);
    CHECK(other < 3);

    // min_tries is a setting
    bs::selector<bs::interval_estimation, 2> once{timeout_10, 1, bs::interval_estimation{.min_tries = 1}};
    const std::size_t a = once.choose();
    once.record(a, {true, 1.0});
    CHECK(once.choose() == 1 - a);
}

TEST_CASE("interval estimation counts a failure as the longest allowed duration") {
    // with a timeout: a failure counts as the timeout, whatever its own duration
    bs::selector<bs::interval_estimation, 2> s{{borg::reward_kind::success, 7.0}, 1};
    s.record(0, {false, 0.5});
    CHECK(s.stats(0).plays == 1);
    CHECK(s.stats(0).successes == 0);
    CHECK(s.stats(0).reward_sum == 0.0);
    CHECK(s.stats(0).durations.count == 1);
    CHECK(s.stats(0).durations.mean == 7.0);
    s.record(0, {true, 1.0});
    CHECK(s.stats(0).durations.mean == 4.0);

    // without one: twice the longest duration seen so far (its own if longer; 1 s before anything)
    bs::selector<bs::interval_estimation, 2> u{};
    u.record(0, {false, 0.0});
    CHECK(u.stats(0).durations.mean == 1.0);
    u.record(1, {true, 3.0});
    u.record(0, {false, 0.5});
    CHECK(u.stats(0).durations.mean == (1.0 + 6.0) / 2);
    u.record(0, {false, 10.0});
    CHECK(u.stats(0).durations.mean == (1.0 + 6.0 + 20.0) / 3);

    // so a fast arm that fails half the time (failures count as 10 s) loses to a reliable 2 s arm
    bs::selector<bs::interval_estimation, 2> pick{timeout_10, 3};
    bs::splitmix64 world{4};
    std::size_t reliable = 0;
    for (int k = 0; k != 1000; ++k) {
        const std::size_t i = pick.choose();
        if (k >= 500) reliable += i == 1;
        if (i == 0)
            pick.record(0, {world.uniform() < 0.5, 1.0});
        else
            pick.record(1, {true, 2.0 + 0.1 * world.uniform()});
    }
    CHECK(reliable > 450);
}

TEST_CASE("a selector is deterministic for its seed, and a record it cannot use is ignored") {
    auto sequence = [](std::uint64_t seed) {
        bs::selector<bs::thompson, 4> s{{}, seed};
        bs::splitmix64 world{1};
        std::vector<std::size_t> got;
        for (int k = 0; k != 200; ++k) {
            got.push_back(s.choose());
            s.record(got.back(), {world.uniform() < 0.5, 1.0});
        }
        return got;
    };
    CHECK(sequence(5) == sequence(5));
    CHECK(sequence(5) != sequence(6));

    bs::selector<bs::ucb1, 2> s;
    s.record(2, {true, 1.0});                 // no such arm
    s.record(0, {true, -1.0});                // a negative duration
    s.record(0, {true, std::nan("")});        // not a number
    s.record(0, {true, std::numeric_limits<double>::infinity()});  // a clock gone wrong
    s.record(1, {false, std::numeric_limits<double>::infinity()});
    CHECK(s.stats(0).plays == 0);
    CHECK(s.stats(1).plays == 0);
    s.record(0, {true, 1.0});
    s.reset();
    CHECK(s.stats(0).plays == 0);
    CHECK(s.stats(0).durations.count == 0);
}
