// What the executive teaches the selectors: a run that finished without the
// failed flag is a success with its duration, one stopped with the flag a
// failure, one stopped by its parent before either nothing; retry_next; and
// the example of the issue, a behavior whose first implementation fails
// often, learned through the executive.
#include "implementations.hpp"

#include <algorithm>
#include <cstddef>
#include <string>
#include <vector>

#include <borg/executive.hpp>

#include <doctest/doctest.h>

namespace bs = borg::select;

namespace {

bool same(const bs::arm_stats& a, const bs::arm_stats& b) {
    return a.plays == b.plays && a.successes == b.successes && a.reward_sum == b.reward_sum &&
           a.durations.count == b.durations.count && a.durations.mean == b.durations.mean &&
           a.durations.m2 == b.durations.m2;
}

using strings = std::vector<std::string>;

}  // namespace

TEST_CASE("a child's success is recorded with its duration, a failure when it is stopped with the failed flag") {
    selt::lab lab;
    borg::executive<sel::teacher, selt::lab> exec{lab};
    auto& m = exec.memory();
    auto& sel = exec.selector<sel::student>();
    auto student = [&] { return *exec.find("teacher/student"); };
    exec.start();
    exec.tick(0.0);
    REQUIRE(student().status == borg::status::running);
    REQUIRE(student().implementation == "student_a");  // fixed: the first
    CHECK(sel.stats(0).plays == 0);

    SUBCASE("finished without the failed flag: a success of its duration") {
        m.write<sel::keys::child_done>(true, 1.5);
        exec.tick(1.5);
        REQUIRE(student().status == borg::status::finished);
        CHECK(sel.stats(0).plays == 1);
        CHECK(sel.stats(0).successes == 1);
        CHECK(sel.stats(0).reward_sum == 1.0);
        CHECK(sel.stats(0).durations.count == 1);
        CHECK(sel.stats(0).durations.mean == doctest::Approx(1.5));
        CHECK(sel.stats(1).plays == 0);
        // the next run, restarted by its parent at 2 s, succeeds in 0.25 s
        m.write<sel::keys::child_done>(false, 2.0);
        lab.restart_student = true;
        exec.tick(2.0);  // restarted: idle
        exec.tick(2.0);  // started again
        REQUIRE(student().status == borg::status::running);
        m.write<sel::keys::child_done>(true, 2.25);
        exec.tick(2.25);
        CHECK(sel.stats(0).plays == 2);
        CHECK(sel.stats(0).successes == 2);
        CHECK(sel.stats(0).durations.mean == doctest::Approx((1.5 + 0.25) / 2));
    }
    SUBCASE("set_failed, then stopped by its parent: a failure") {
        lab.student_fail = true;
        exec.tick(1.0);
        REQUIRE(student().failed);
        REQUIRE(student().status == borg::status::running);
        CHECK(sel.stats(0).plays == 0);  // the flag alone teaches nothing yet
        lab.stop_student = true;
        exec.tick(2.0);
        REQUIRE(student().status == borg::status::stopped);
        CHECK(sel.stats(0).plays == 1);
        CHECK(sel.stats(0).successes == 0);
        CHECK(sel.stats(0).reward_sum == 0.0);
        CHECK(sel.stats(0).durations.mean == 50.0);  // a failure counts as the timeout
    }
    SUBCASE("its exception with stop_on_exception: a failure") {
        m.write<sel::keys::child_boom>(true, 3.0);
        exec.tick(3.0);
        REQUIRE(student().status == borg::status::stopped);
        REQUIRE(student().failed);
        CHECK(sel.stats(0).plays == 1);
        CHECK(sel.stats(0).successes == 0);
    }
    SUBCASE("timed out, then its parent finished: a failure") {
        exec.tick(50.5);
        REQUIRE(student().failed);
        REQUIRE(student().status == borg::status::running);
        m.write<sel::keys::parent_done>(true, 51.0);
        exec.tick(51.0);
        CHECK(exec.status() == borg::status::finished);
        CHECK(sel.stats(0).plays == 1);
        CHECK(sel.stats(0).successes == 0);
        // the teacher itself finished without the flag: a success of 51 s
        CHECK(exec.selector<sel::teacher>().stats(0).successes == 1);
        CHECK(exec.selector<sel::teacher>().stats(0).durations.mean == doctest::Approx(51.0));
    }
    SUBCASE("finished with the failed flag: a failure") {
        lab.student_fail = true;
        exec.tick(1.0);
        REQUIRE(student().failed);
        m.write<sel::keys::child_done>(true, 2.0);
        exec.tick(2.0);
        REQUIRE(student().status == borg::status::finished);
        CHECK(sel.stats(0).plays == 1);
        CHECK(sel.stats(0).successes == 0);
    }
}

TEST_CASE("no lesson when the parent stops a running child before it finished or failed") {
    selt::lab lab;
    borg::executive<sel::teacher, selt::lab> exec{lab};
    auto& m = exec.memory();
    auto& sel = exec.selector<sel::student>();
    auto student = [&] { return *exec.find("teacher/student"); };
    // something learned already, so that "unchanged" means something
    sel.record(0, {true, 2.0});
    sel.record(0, {false, 1.0});
    sel.record(1, {true, 4.0});
    const bs::arm_stats before0 = sel.stats(0), before1 = sel.stats(1);
    auto unchanged = [&] { return same(sel.stats(0), before0) && same(sel.stats(1), before1); };

    exec.start();
    exec.tick(0.0);
    REQUIRE(student().status == borg::status::running);

    SUBCASE("stopped") {
        lab.stop_student = true;
        exec.tick(1.0);
        REQUIRE(student().status == borg::status::stopped);
        REQUIRE_FALSE(student().failed);
        CHECK(unchanged());
    }
    SUBCASE("restarted") {
        lab.restart_student = true;
        exec.tick(1.0);
        REQUIRE(student().status == borg::status::idle);
        CHECK(unchanged());
    }
    SUBCASE("its parent finished") {
        m.write<sel::keys::parent_done>(true, 1.0);
        exec.tick(1.0);
        REQUIRE(exec.status() == borg::status::finished);
        CHECK(unchanged());
    }
    SUBCASE("the executive stopped everything") {
        exec.stop();
        CHECK(exec.status() == borg::status::stopped);
        CHECK(unchanged());
        CHECK(exec.selector<sel::teacher>().stats(0).plays == 0);
    }
    SUBCASE("the root started again") {
        exec.start();
        exec.tick(1.0);
        CHECK(unchanged());
        CHECK(exec.selector<sel::teacher>().stats(0).plays == 0);
    }
}

TEST_CASE("a failed root: stopped by its exception (stop_on_exception) or by the caller, a failure") {
    selt::lab lab;
    lab.fail_percent[0] = lab.fail_percent[1] = 0;  // the coins would finish; the tests fail them
    borg::executive<sel::coin_ucb1, selt::lab> exec{lab};
    auto& m = exec.memory();
    auto& sel = exec.selector<sel::coin_ucb1>();
    auto total = [&] { return sel.stats(0).plays + sel.stats(1).plays; };

    // the exception, with stop_on_exception: stopped at once
    exec.start({}, true);
    exec.tick(0.0);
    m.write<sel::keys::boom>(true, 0.1);
    exec.tick(0.1);
    REQUIRE(exec.status() == borg::status::stopped);
    REQUIRE(exec.failed());
    CHECK(total() == 1);
    CHECK(sel.stats(exec.root().implementation_index()).successes == 0);

    // the exception without it: the flag, still running, nothing learned until the caller stops it
    exec.start({}, false);
    exec.tick(0.2);
    REQUIRE(exec.failed());
    REQUIRE(exec.status() == borg::status::running);
    CHECK(total() == 1);
    exec.stop();
    CHECK(total() == 2);

    // started again while failed: the stop that comes first teaches the failure
    exec.start({}, false);
    exec.tick(0.3);
    REQUIRE(exec.failed());
    exec.start({}, false);
    CHECK(total() == 3);
    m.write<sel::keys::boom>(false, 0.4);
    exec.tick(0.4);
    exec.tick(0.5);
    exec.tick(0.6);  // the coin writes done in its third update
    exec.tick(0.7);
    REQUIRE(exec.status() == borg::status::finished);
    CHECK(total() == 4);
    CHECK(sel.stats(0).successes + sel.stats(1).successes == 1);
}

TEST_CASE("retry_next: after a failure the next best implementation not yet tried in this start takes over") {
    selt::lab lab;
    borg::executive<sel::retrier, selt::lab> exec{lab};
    auto& m = exec.memory();
    auto& sel = exec.selector<sel::retrier>();
    // UCB1 with equal plays: the best mean first, c (0.9), then a (0.5), then b (0.1)
    auto seeded = [](std::uint64_t successes) {
        bs::arm_stats s;
        s.plays = 10;
        s.successes = successes;
        s.reward_sum = static_cast<double>(successes);
        for (std::uint64_t k = 0; k != 10; ++k) s.durations.add(1.0);
        return s;
    };
    sel.set_stats(0, seeded(5));
    sel.set_stats(1, seeded(1));
    sel.set_stats(2, seeded(9));
    double t = 0;
    auto tick = [&] {
        exec.tick(t);
        t += 1.0;
    };

    SUBCASE("every one fails: each is tried once, best first, then it stays failed") {
        lab.fails = 0b111;
        exec.start();
        for (int k = 0; k != 10; ++k) tick();
        CHECK(lab.started == strings{"retry_c", "retry_a", "retry_b"});
        CHECK(exec.status() == borg::status::running);
        CHECK(exec.failed());
        CHECK(sel.stats(2).plays == 11);  // c and a: recorded when replaced
        CHECK(sel.stats(0).plays == 11);
        CHECK(sel.stats(1).plays == 10);  // b: not yet, it still runs
        exec.stop();
        CHECK(sel.stats(1).plays == 11);
        CHECK(sel.stats(0).successes == 5);
        CHECK(sel.stats(1).successes == 1);
        CHECK(sel.stats(2).successes == 9);
        // the next start tries all three again, each once
        lab.started.clear();
        exec.start();
        for (int k = 0; k != 10; ++k) tick();
        std::vector<std::string> sorted = lab.started;
        std::sort(sorted.begin(), sorted.end());
        CHECK(sorted == strings{"retry_a", "retry_b", "retry_c"});
    }
    SUBCASE("the first fails, the next succeeds: a failure and a success with its own duration") {
        lab.fails = 0b100;
        exec.start();
        tick();  // t = 0: c starts (at the first tick), fails in its update
        tick();  // t = 1: replaced by a
        tick();  // t = 2: a writes done
        tick();  // t = 3: a finished
        CHECK(lab.started == strings{"retry_c", "retry_a"});
        REQUIRE(exec.status() == borg::status::finished);
        CHECK_FALSE(exec.failed());
        CHECK(sel.stats(2).plays == 11);
        CHECK(sel.stats(2).successes == 9);
        CHECK(sel.stats(0).plays == 11);
        CHECK(sel.stats(0).successes == 6);
        CHECK(sel.stats(0).durations.mean == doctest::Approx((10 * 1.0 + 2.0) / 11));  // from 1 s to 3 s
        CHECK(sel.stats(1).plays == 10);
    }
    SUBCASE("a timeout is a failure too") {
        lab.hangs = 0b100;
        exec.start();
        for (int k = 0; k != 60; ++k) tick();
        CHECK(lab.started == strings{"retry_c", "retry_a"});
        CHECK(exec.status() == borg::status::finished);
        CHECK(sel.stats(2).plays == 11);
        CHECK(sel.stats(2).successes == 9);
        CHECK(sel.stats(0).successes == 6);
    }
    SUBCASE("an exception without stop_on_exception: the next one, in the same tick") {
        lab.hangs = 0b100;  // c would run on
        exec.start({}, false);
        tick();  // c starts
        m.write<sel::keys::boom>(true, t);
        tick();  // the exception: c is replaced by a
        CHECK(lab.started == strings{"retry_c", "retry_a"});
        m.write<sel::keys::boom>(false, t);
        tick();  // a writes done
        tick();
        CHECK(exec.status() == borg::status::finished);
        CHECK(sel.stats(2).plays == 11);
        CHECK(sel.stats(0).successes == 6);
    }
    SUBCASE("an exception with stop_on_exception stops it: no retry") {
        lab.hangs = 0b100;
        exec.start({}, true);
        tick();
        m.write<sel::keys::boom>(true, t);
        tick();
        CHECK(lab.started == strings{"retry_c"});
        CHECK(exec.status() == borg::status::stopped);
        CHECK(sel.stats(2).plays == 11);
    }
}

TEST_CASE("retry_next = 1 retries once per start; without retry_next a failure is not retried") {
    selt::lab lab;
    lab.fails = 0b111;
    {
        borg::executive<sel::retry_once, selt::lab> exec{lab};
        exec.start();
        for (int k = 0; k != 10; ++k) exec.tick(k);
        CHECK(lab.started == strings{"once_a", "once_b"});
        CHECK(exec.failed());
        CHECK(exec.status() == borg::status::running);
        const auto& sel = exec.selector<sel::retry_once>();
        CHECK(sel.stats(0).plays == 1);
        CHECK(sel.stats(1).plays == 0);
        exec.start();  // b's failure is taught by the stop; retries count per start; round robin goes on with c
        CHECK(sel.stats(1).plays == 1);
        for (int k = 10; k != 20; ++k) exec.tick(k);
        CHECK(lab.started == strings{"once_a", "once_b", "once_c", "once_a"});
        CHECK(sel.stats(0).plays == 1);
        CHECK(sel.stats(2).plays == 1);
        exec.stop();
        CHECK(sel.stats(0).plays == 2);
        CHECK(sel.stats(0).successes == 0);
    }
    lab.started.clear();
    {
        borg::executive<sel::no_retry, selt::lab> exec{lab};
        exec.start();
        for (int k = 0; k != 10; ++k) exec.tick(k);
        CHECK(lab.started == strings{"no_retry_a"});
        CHECK(exec.failed());
        CHECK(exec.selector<sel::no_retry>().stats(0).plays == 0);
        exec.stop();
        CHECK(exec.selector<sel::no_retry>().stats(0).plays == 1);
    }
}

namespace {

/// What `starts` runs of Coin through the executive did: the better
/// implementation's share of the last half of the starts.
struct coin_result {
    double good_share_last_half = 0;
    std::size_t good_total = 0;
};

template <class Coin>
coin_result run_coin(std::uint64_t seed, int starts) {
    selt::lab lab;
    lab.rng.seed(seed);
    borg::executive<Coin, selt::lab> exec{lab, {}, seed};
    auto& m = exec.memory();
    coin_result r;
    std::size_t good_last_half = 0;
    double t = 0;
    for (int s = 0; s != starts; ++s) {
        m.write(sel::mem::done, false, t);
        m.write(sel::mem::boom, false, t);
        exec.start({}, true);  // the exception stops it
        for (int k = 0; k != 10 && exec.status() == borg::status::running && !exec.failed(); ++k) {
            exec.tick(t);
            t += 0.1;
        }
        REQUIRE(exec.status() != borg::status::idle);
        if (exec.status() == borg::status::running) {
            REQUIRE(exec.failed());  // set_failed: the caller stops it
            exec.stop();
        }
        const bool good = exec.root().implementation_index() == 1;
        r.good_total += good;
        if (s >= starts / 2) good_last_half += good;
        t += 1.0;
    }
    r.good_share_last_half = static_cast<double>(good_last_half) / (starts - starts / 2);
    // every run taught its selector exactly one lesson, the right one
    const auto& sel = exec.selector(Coin{});
    CHECK(sel.stats(0).plays + sel.stats(1).plays == static_cast<std::uint64_t>(starts));
    CHECK(sel.stats(0).successes + sel.stats(1).successes == lab.successes);
    CHECK(lab.set_failed > 0);
    CHECK(lab.exceptions > 0);
    CHECK(lab.successes + lab.set_failed + lab.exceptions == static_cast<unsigned>(starts));
    return r;
}

}  // namespace

TEST_CASE_TEMPLATE("the issue's example: of two implementations failing 60 % and 10 % of the time, the "
                   "executive's selector ends up choosing the better one",
                   Coin, sel::coin_ucb1, sel::coin_thompson, sel::coin_ie, sel::coin_eps) {
    for (std::uint64_t seed : {1u, 2u, 3u}) {
        CAPTURE(seed);
        const coin_result r = run_coin<Coin>(seed, 300);
        MESSAGE(Coin::name << " seed " << seed << ": the better one in " << r.good_share_last_half * 100
                           << " % of the last 150 starts, " << r.good_total << " of 300 in all");
        CHECK(r.good_share_last_half > 0.75);
        CHECK(r.good_total > 180);
    }
}
