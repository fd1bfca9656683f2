// selection-regret - the pseudo-regret of every borg selector on the Bernoulli
// bandits of Auer, Cesa-Bianchi and Fischer, "Finite-time analysis of the
// multiarmed bandit problem" (Machine Learning 47, 2002), and on a duration
// set-up where the cost of an implementation is its expected time.
//
// For every selector, case and seed the selector runs `plays` times against a
// simulated environment; the regret of one play is the gap of the chosen arm
// (true means, not the drawn outcome), summed over the plays and averaged over
// the seeds. Printed beside it: Auer et al.'s Theorem 1 bound for UCB1 at n
// plays, sum_{i: d_i > 0} 8 ln n / d_i + (1 + pi^2 / 3) sum_i d_i, and the
// share of plays on the best arm.
//
// Determinism: the selector's seed and the environment's streams derive from
// (seed index, case, selector); each arm has its own outcome stream, so the
// k-th run of an arm gives the same outcome to every selector (common random
// numbers). The order of the arms is shuffled per seed, so neither `fixed`
// (which starts implementation 0) nor the lowest-index tie-breaking of the
// policies favours the best arm. Threads only split the jobs; the results are
// gathered in a fixed order, so the output does not depend on them.

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <functional>
#include <numbers>
#include <string>
#include <thread>
#include <type_traits>
#include <utility>
#include <vector>

#include <CLI/CLI.hpp>
#include <fmt/core.h>
#include <nlohmann/json.hpp>

#include "borg/select.hpp"

namespace {

namespace bs = borg::select;

// ------------------------------------------------------------------ the cases

/// One set-up: N arms, each succeeding with probability p[i]; a success
/// takes about mean[i] seconds (normal, sd = sd_fraction * mean, redrawn
/// until in (0, timeout)); a failure costs the timeout.
template <std::size_t N>
struct bandit_case {
    const char* name;
    const char* description;
    std::array<double, N> p;
    std::array<double, N> mean;
    double sd_fraction;  // 0: every success takes exactly mean[i]
    double timeout;      // what a failure costs; the selectors' max_duration
    bool bernoulli;      // reward kind success, regret in expected successes, UCB1 bound applies
};

template <std::size_t N>
constexpr std::array<double, N> filled(double first, double rest) {
    std::array<double, N> a{};
    a.fill(rest);
    a[0] = first;
    return a;
}

// Bernoulli: a success takes 1 s and a failure counts as max_duration = 2 s,
// so that interval estimation (which learns durations) sees the same problem:
// expected cost 2 - p, the same gaps as in success probability.
constexpr bandit_case<2> auer2{"auer2_0.9_0.6", "2 arms, p = 0.9, 0.6 (Bernoulli, reward success)",
                               {0.9, 0.6}, {1.0, 1.0}, 0.0, 2.0, true};
constexpr bandit_case<10> auer10_06{"auer10_0.9_0.6", "10 arms, p = 0.9 and nine at 0.6 (Bernoulli, reward success)",
                                    filled<10>(0.9, 0.6), filled<10>(1.0, 1.0), 0.0, 2.0, true};
constexpr bandit_case<10> auer10_08{"auer10_0.9_0.8", "10 arms, p = 0.9 and nine at 0.8 (Bernoulli, reward success)",
                                    filled<10>(0.9, 0.8), filled<10>(1.0, 1.0), 0.0, 2.0, true};
// Durations: A 95 % in ~8 s, B 70 % in ~4 s, C 90 % in ~12 s, sd 20 %, a
// failure costs the 30 s timeout. Expected costs p mean + (1 - p) timeout:
// A 9.1 s (best), B 11.8 s, C 13.8 s. Bandits get reward success_per_second.
constexpr bandit_case<3> durations{"durations_ABC",
                                   "A 95 % in ~8 s, B 70 % in ~4 s, C 90 % in ~12 s, sd 20 %, "
                                   "failure = 30 s timeout (regret in seconds)",
                                   {0.95, 0.70, 0.90}, {8.0, 4.0, 12.0}, 0.2, 30.0, false};

constexpr std::size_t case_count = 4;

// ------------------------------------------------------------------ the selectors

constexpr std::array<const char*, 6> selector_names{"interval_estimation", "ucb1", "thompson",
                                                    "epsilon_greedy", "round_robin", "fixed"};
constexpr bool is_learning(std::size_t s) { return s < 4; }

// ------------------------------------------------------------------ randomness

constexpr std::uint64_t mix(std::uint64_t a, std::uint64_t b) {
    bs::splitmix64 g(a * 0x9E3779B97F4A7C15ull ^ (b + 0xD1B54A32D192ED03ull));
    g.next();
    return g.next();
}
constexpr std::uint64_t derive(std::uint64_t seed, std::uint64_t case_index, std::uint64_t stream,
                               std::uint64_t sub = 0) {
    return mix(mix(mix(mix(0xB0A6'5E1E'C7ED'0001ull, seed), case_index), stream), sub);
}

/// Standard normal by Box-Muller (our own, so that the draws do not depend on
/// the standard library's distributions).
double normal(bs::splitmix64& g) {
    const double u1 = 1.0 - g.uniform();  // (0, 1]
    const double u2 = g.uniform();
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
}

// ------------------------------------------------------------------ one run

struct run_result {
    double regret = 0;
    double best_share = 0;
};

template <std::size_t N>
std::array<double, N> gaps_of(const bandit_case<N>& c) {
    std::array<double, N> g{};
    if (c.bernoulli) {
        const double best = *std::max_element(c.p.begin(), c.p.end());
        for (std::size_t i = 0; i != N; ++i) g[i] = best - c.p[i];
    } else {
        std::array<double, N> cost{};
        for (std::size_t i = 0; i != N; ++i) cost[i] = c.p[i] * c.mean[i] + (1 - c.p[i]) * c.timeout;
        const double best = *std::min_element(cost.begin(), cost.end());
        for (std::size_t i = 0; i != N; ++i) g[i] = cost[i] - best;
    }
    return g;
}

template <std::size_t N>
std::size_t best_arm(const bandit_case<N>& c) {
    const auto g = gaps_of(c);
    return static_cast<std::size_t>(std::min_element(g.begin(), g.end()) - g.begin());
}

template <class Policy, std::size_t N>
run_result run_one(const bandit_case<N>& c, std::size_t case_index, std::size_t selector_index,
                   std::uint64_t seed, std::uint64_t plays) {
    const auto gap = gaps_of(c);
    const std::size_t best = best_arm(c);

    // The environment: slot j (implementation j as the selector sees it) is
    // model arm perm[j]; model arm m draws from its own stream.
    std::array<std::size_t, N> perm{};
    for (std::size_t j = 0; j != N; ++j) perm[j] = j;
    bs::splitmix64 shuffle(derive(seed, case_index, 1));
    for (std::size_t j = N; j > 1; --j) std::swap(perm[j - 1], perm[shuffle.below(j)]);
    std::array<bs::splitmix64, N> stream = [&]<std::size_t... M>(std::index_sequence<M...>) {
        return std::array<bs::splitmix64, N>{bs::splitmix64(derive(seed, case_index, 2, M))...};
    }(std::make_index_sequence<N>{});

    // The selector, set up as a behavior would be.
    bs::selector_settings settings;
    settings.max_duration = c.timeout;
    if constexpr (std::is_same_v<Policy, bs::interval_estimation>)
        settings.reward = borg::reward_kind::success;  // unused: it learns durations
    else
        settings.reward = c.bernoulli ? borg::reward_kind::success : borg::reward_kind::success_per_second;
    bs::selector<Policy, N> sel(settings, derive(seed, case_index, 3, selector_index));

    std::array<std::uint64_t, N> count{};
    for (std::uint64_t t = 0; t != plays; ++t) {
        const std::size_t j = sel.choose(0);
        if (j >= N) break;  // cannot happen with nothing excluded
        const std::size_t m = perm[j];
        ++count[m];
        bs::splitmix64& g = stream[m];
        const bool success = g.uniform() < c.p[m];
        double duration = c.timeout;
        if (success) {
            duration = c.mean[m];
            if (c.sd_fraction > 0) {
                do duration = c.mean[m] * (1 + c.sd_fraction * normal(g));
                while (!(duration > 0 && duration < c.timeout));
            }
        }
        sel.record(j, bs::outcome{success, duration});
    }

    run_result r;
    for (std::size_t m = 0; m != N; ++m) r.regret += static_cast<double>(count[m]) * gap[m];
    r.best_share = plays ? static_cast<double>(count[best]) / static_cast<double>(plays) : 0.0;
    return r;
}

template <std::size_t N>
run_result run_selector(const bandit_case<N>& c, std::size_t case_index, std::size_t s, std::uint64_t seed,
                        std::uint64_t plays) {
    switch (s) {
        case 0: return run_one<bs::interval_estimation>(c, case_index, s, seed, plays);
        case 1: return run_one<bs::ucb1>(c, case_index, s, seed, plays);
        case 2: return run_one<bs::thompson>(c, case_index, s, seed, plays);
        case 3: return run_one<bs::epsilon_greedy>(c, case_index, s, seed, plays);
        case 4: return run_one<bs::round_robin>(c, case_index, s, seed, plays);
        default: return run_one<bs::fixed>(c, case_index, s, seed, plays);
    }
}

run_result run_job(std::size_t case_index, std::size_t s, std::uint64_t seed, std::uint64_t plays) {
    switch (case_index) {
        case 0: return run_selector(auer2, case_index, s, seed, plays);
        case 1: return run_selector(auer10_06, case_index, s, seed, plays);
        case 2: return run_selector(auer10_08, case_index, s, seed, plays);
        default: return run_selector(durations, case_index, s, seed, plays);
    }
}

// ------------------------------------------------------------------ case facts

struct case_info {
    std::string name;
    std::string description;
    bool bernoulli;
    std::function<double(std::uint64_t)> ucb1_bound;  // only for Bernoulli cases
};

/// Auer et al. 2002, Theorem 1: the expected regret of UCB1 after n plays is
/// at most sum_{i: d_i > 0} 8 ln n / d_i + (1 + pi^2 / 3) sum_i d_i.
template <std::size_t N>
double ucb1_bound(const bandit_case<N>& c, std::uint64_t n) {
    const auto gap = gaps_of(c);
    const double ln_n = std::log(static_cast<double>(n));
    double a = 0, b = 0;
    for (const double d : gap) {
        if (d > 1e-12) a += 8 * ln_n / d;
        b += d;
    }
    return a + (1 + std::numbers::pi * std::numbers::pi / 3) * b;
}

template <std::size_t N>
case_info info_of(const bandit_case<N>& c) {
    return {c.name, c.description, c.bernoulli, [&c](std::uint64_t n) { return ucb1_bound(c, n); }};
}

}  // namespace

int main(int argc, char** argv) {
    CLI::App app{"selection-regret: the pseudo-regret of borg's selectors on the Bernoulli bandits of "
                 "Auer, Cesa-Bianchi and Fischer (2002) and on a duration set-up"};
    std::uint64_t plays = 100000;
    std::uint64_t seeds = 20;
    unsigned threads = std::max(1u, std::thread::hardware_concurrency());
    bool json = false;
    app.add_option("--plays", plays, "plays per run")->check(CLI::PositiveNumber);
    app.add_option("--seeds", seeds, "runs per selector and case, averaged")->check(CLI::PositiveNumber);
    app.add_option("--threads", threads, "worker threads (the output does not depend on it)")
        ->check(CLI::Range(1u, 256u));
    app.add_flag("--json", json, "print a JSON array instead of a table");
    CLI11_PARSE(app, argc, argv);

    const std::array<case_info, case_count> cases{info_of(auer2), info_of(auer10_06), info_of(auer10_08),
                                                  info_of(durations)};
    const std::size_t selectors = selector_names.size();

    // Jobs in a fixed order: (selector, case, seed).
    const std::size_t jobs = selectors * case_count * seeds;
    std::vector<run_result> results(jobs);
    std::atomic<std::size_t> next{0};
    auto worker = [&] {
        for (std::size_t k; (k = next.fetch_add(1)) < jobs;) {
            const std::size_t seed = k % seeds;
            const std::size_t case_index = (k / seeds) % case_count;
            const std::size_t s = k / seeds / case_count;
            results[k] = run_job(case_index, s, seed, plays);
        }
    };
    {
        std::vector<std::jthread> pool;
        const unsigned n = static_cast<unsigned>(std::min<std::size_t>(threads, jobs));
        for (unsigned t = 1; t < n; ++t) pool.emplace_back(worker);
        worker();
    }

    struct row {
        std::string selector, case_name;
        double mean_regret, best_share;
        bool has_bound;
        double bound;
        bool over_bound;
    };
    std::vector<row> rows;
    for (std::size_t s = 0; s != selectors; ++s)
        for (std::size_t ci = 0; ci != case_count; ++ci) {
            double regret = 0, share = 0;
            for (std::size_t seed = 0; seed != seeds; ++seed) {
                const run_result& r = results[(s * case_count + ci) * seeds + seed];
                regret += r.regret;
                share += r.best_share;
            }
            regret /= static_cast<double>(seeds);
            share /= static_cast<double>(seeds);
            const bool has_bound = cases[ci].bernoulli;
            const double bound = has_bound ? cases[ci].ucb1_bound(plays) : 0.0;
            rows.push_back({selector_names[s], cases[ci].name, regret, share, has_bound, bound,
                            has_bound && is_learning(s) && regret > bound});
        }

    if (json) {
        nlohmann::ordered_json out = nlohmann::ordered_json::array();
        for (const row& r : rows) {
            nlohmann::ordered_json o;
            o["selector"] = r.selector;
            o["case"] = r.case_name;
            o["plays"] = plays;
            o["seeds"] = seeds;
            o["mean_regret"] = r.mean_regret;
            o["ucb1_bound"] = r.has_bound ? nlohmann::ordered_json(r.bound) : nlohmann::ordered_json(nullptr);
            o["best_arm_share"] = r.best_share;
            out.push_back(std::move(o));
        }
        fmt::print("{}\n", out.dump(2));
        return 0;
    }

    fmt::print("selection-regret: {} plays, {} seeds; regret = sum over plays of the chosen arm's gap\n", plays,
               seeds);
    for (const case_info& c : cases) fmt::print("  {:<16} {}\n", c.name, c.description);
    fmt::print("\n{:<20} {:<16} {:>14} {:>12} {:>10}\n", "selector", "case", "mean regret", "UCB1 bound",
               "best arm");
    fmt::print("{:-<76}\n", "");
    for (const row& r : rows) {
        const std::string bound = r.has_bound ? fmt::format("{:.1f}", r.bound) : std::string("-");
        fmt::print("{:<20} {:<16} {:>14.1f} {:>12} {:>9.1f}%{}\n", r.selector, r.case_name, r.mean_regret, bound,
                   100 * r.best_share, r.over_bound ? "  ABOVE BOUND" : "");
    }
    return 0;
}
