// The tick of a running instance: its order, the postcondition, the
// timeout, exceptions, a postcondition of False, and time going backwards.
#include "implementations.hpp"

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include <doctest/doctest.h>

using strings = std::vector<std::string>;

TEST_CASE("one tick: postcondition, timeout, exceptions, children in order, then update") {
    rtt::reset();
    rtt::logged_executive<rt::order_root> exec;
    auto& m = exec.memory();

    exec.start();
    exec.tick(0.0);  // nothing holds yet: no child starts, only the update runs
    CHECK(rtt::events == strings{"start order_root [order_root_1]", "update order_root"});

    // At 1.0 the timeout (0.5 s) has passed, the exception holds and the
    // children's precondition holds: all of it in one tick, in the contract's order.
    rtt::events.clear();
    m.write<rt::keys::order_go>(true, 1.0);
    m.write<rt::keys::order_boom>(true, 1.0);
    exec.tick(1.0);
    CHECK(rtt::events == strings{
                             "failure order_root (timeout)",
                             "exception order_root (m.isnow(order.boom == true))",
                             "start first [order_leaf_a_1]",
                             "update order_leaf_a",
                             "start second [order_leaf_b_1]",
                             "update order_leaf_b",
                             "update order_root",
                         });
    CHECK(exec.status() == borg::status::running);  // the caller decides: nobody asked to stop it
    CHECK(exec.failed());

    // The postcondition comes first: the tick it holds, no child and no update runs.
    rtt::events.clear();
    m.write<rt::keys::order_done>(true, 1.5);
    exec.tick(1.5);
    CHECK(rtt::events == strings{
                             "on_stop order_leaf_a",
                             "stop first (its parent finished)",
                             "on_stop order_leaf_b",
                             "stop second (its parent finished)",
                             "finish order_root",
                         });
    CHECK(exec.status() == borg::status::finished);
}

TEST_CASE("postcondition true: finished, its running children stopped, its selector told success") {
    rtt::reset();
    rtt::logged_executive<rt::order_root> exec;
    auto& m = exec.memory();
    exec.start();
    m.write<rt::keys::order_go>(true, 0.0);
    exec.tick(0.0);
    REQUIRE(exec.find("order_root/first")->status == borg::status::running);
    REQUIRE(exec.find("order_root/second")->status == borg::status::running);

    m.write<rt::keys::order_done>(true, 0.25);
    exec.tick(0.25);
    CHECK(exec.status() == borg::status::finished);
    CHECK_FALSE(exec.failed());
    CHECK(rtt::count("stop first (its parent finished)") == 1);
    CHECK(rtt::count("stop second (its parent finished)") == 1);
    CHECK(rtt::position("stop second (its parent finished)") < rtt::position("finish order_root"));
    CHECK(rtt::position("on_stop order_leaf_a") < rtt::position("finish order_root"));

    const auto& root_stats = exec.selector<rt::order_root>().stats(0);
    CHECK(root_stats.plays == 1);
    CHECK(root_stats.successes == 1);
    CHECK(root_stats.durations.mean == doctest::Approx(0.25));
    // the children were stopped by their parent before they finished or failed: no lesson
    CHECK(exec.selector<rt::order_leaf_a>().stats(0).plays == 0);
    CHECK(exec.selector<rt::order_leaf_b>().stats(0).plays == 0);

    SUBCASE("postcondition and exception in the same tick: finished, the exception not even looked at") {
        rtt::logged_executive<rt::order_root> other;
        other.start();
        other.tick(0.0);
        other.memory().write<rt::keys::order_done>(true, 0.1);
        other.memory().write<rt::keys::order_boom>(true, 0.1);
        other.tick(0.1);
        CHECK(other.status() == borg::status::finished);
        CHECK_FALSE(other.failed());
        CHECK(rtt::lines_starting("exception").empty());
    }

    // a finished instance does nothing more
    rtt::events.clear();
    exec.tick(0.5);
    exec.tick(5.0);
    CHECK(rtt::events.empty());
    CHECK(exec.status() == borg::status::finished);
}

TEST_CASE("elapsed > timeout sets the failed flag (reason timeout) and the behavior keeps running") {
    rtt::reset();
    rtt::logged_executive<rt::slow> exec;
    exec.start();
    exec.tick(0.0);
    exec.tick(0.5);
    exec.tick(1.0);  // elapsed 1.0 is not more than the timeout
    CHECK_FALSE(exec.failed());
    CHECK(exec.reasons().empty());

    exec.tick(1.5);
    CHECK(exec.failed());
    CHECK(exec.status() == borg::status::running);
    REQUIRE(exec.reasons().size() == 1);
    CHECK(exec.reasons()[0].kind == borg::failure_reason::timeout);
    CHECK(exec.reasons()[0].text == "timeout");
    CHECK(exec.reasons()[0].at == 1.5);

    const auto updates_before = rtt::count("update slow");
    exec.tick(2.0);
    exec.tick(3.0);
    CHECK(rtt::count("update slow") == updates_before + 2);  // still running, still updated
    CHECK(rtt::count("failure slow (timeout)") == 1);       // reported once
    CHECK(exec.reasons().size() == 1);

    exec.memory().write<rt::keys::slow_done>(true, 3.5);
    exec.tick(3.5);
    CHECK(exec.status() == borg::status::finished);
    CHECK(exec.failed());  // the flag stays
    CHECK(exec.selector<rt::slow>().stats(0).successes == 0);

    SUBCASE("started before the first tick: its clock starts at the first tick") {
        rtt::logged_executive<rt::slow> late;
        late.start();
        late.tick(100.0);
        late.tick(100.9);
        CHECK_FALSE(late.failed());
        late.tick(101.1);
        CHECK(late.failed());
    }
}

TEST_CASE("an exception sets the failed flag with its text, and stops the child only when asked") {
    rtt::reset();
    rtt::logged_executive<rt::exc_parent> exec;
    auto& m = exec.memory();
    rtt::ctl.ask_stop = true;  // the parent's first update: child<"asked">().stop_in_case_of_exception(true)
    exec.start();
    exec.tick(0.0);
    CHECK(rtt::ctl.by_name_keeper);
    CHECK_FALSE(rtt::ctl.by_name_nobody);
    for (const char* c : {"exc_parent/stopper", "exc_parent/keeper", "exc_parent/asked"}) {
        CAPTURE(c);
        REQUIRE(exec.find(c));
        CHECK(exec.find(c)->status == borg::status::running);
        CHECK_FALSE(exec.find(c)->failed);
    }

    m.write<rt::keys::boom>(true, 1.0);
    exec.tick(1.0);
    const auto stopper = exec.find("exc_parent/stopper");
    const auto keeper = exec.find("exc_parent/keeper");
    const auto asked = exec.find("exc_parent/asked");
    REQUIRE(stopper);
    REQUIRE(keeper);
    REQUIRE(asked);
    CHECK(stopper->status == borg::status::stopped);  // stop_on_exception = true in behaviors.config
    CHECK(keeper->status == borg::status::running);   // not asked: failed, but running
    CHECK(asked->status == borg::status::stopped);    // asked from C++
    for (const auto& i : {*stopper, *keeper, *asked}) {
        CAPTURE(i.name);
        CHECK(i.failed);
        REQUIRE(i.reasons.size() == 1);
        CHECK(i.reasons[0].kind == borg::failure_reason::exception);
        CHECK(i.reasons[0].text == "m.isnow(boom == true)");
    }
    CHECK(rtt::count("exception stopper (m.isnow(boom == true))") == 1);
    CHECK(rtt::count("stop stopper (exception)") == 1);
    CHECK(rtt::count("stop keeper (exception)") == 0);
    CHECK_FALSE(exec.failed());  // a child's exception is not its parent's
    CHECK(exec.status() == borg::status::running);

    const auto keeper_updates = rtt::count("update fragile");
    exec.tick(2.0);
    CHECK(rtt::count("update fragile") == keeper_updates + 1);  // only keeper is still updated
    CHECK(rtt::count("exception keeper (m.isnow(boom == true))") == 1);
    CHECK(exec.find("exc_parent/stopper")->status == borg::status::stopped);

    // asked later, while the exception still holds: stopped at its next tick
    rtt::ctl.ask_keeper = true;
    exec.tick(3.0);
    CHECK(exec.find("exc_parent/keeper")->status == borg::status::running);
    exec.tick(4.0);
    CHECK(exec.find("exc_parent/keeper")->status == borg::status::stopped);
    CHECK(rtt::count("stop keeper (exception)") == 1);

    SUBCASE("the root: stopped on an exception only with start(params, true)") {
        rtt::logged_executive<rt::fragile> keep, stop;
        keep.start({}, false);
        stop.start({}, true);
        keep.memory().write<rt::keys::boom>(true, 0.0);
        stop.memory().write<rt::keys::boom>(true, 0.0);
        keep.tick(0.0);
        stop.tick(0.0);
        CHECK(keep.status() == borg::status::running);
        CHECK(keep.failed());
        CHECK(stop.status() == borg::status::stopped);
        CHECK(stop.failed());
        REQUIRE(stop.reasons().size() == 1);
        CHECK(stop.reasons()[0].text == "m.isnow(boom == true)");
    }
}

TEST_CASE("a postcondition of False never finishes") {
    rtt::reset();
    static_assert(rt::forever::postcondition.text == "False");
    rtt::logged_executive<rt::forever> exec;
    exec.start();
    for (int i = 0; i <= 1000; ++i) exec.tick(i * 3600.0);
    CHECK(exec.status() == borg::status::running);
    CHECK_FALSE(exec.failed());
    CHECK(rtt::count("update forever") == 1001);
    CHECK(rtt::lines_starting("finish").empty());
}

TEST_CASE("the timeout at its boundary: failed exactly when now - start > timeout, in double arithmetic") {
    // The deadline is computed at the start (borg/detail/time_bound.hpp); it must
    // agree with the subtraction for starts where rounding matters.
    for (const double start : {0.1, 0.3, 1.0 / 3.0, 7.7, 1e6 + 0.1}) {
        rtt::reset();
        rtt::logged_executive<rt::slow> exec;  // timeout 1.0
        exec.tick(start);
        exec.start();
        double now = start + 1.0;
        for (int k = 0; k < 4; ++k) now = borg::detail::next_down(now);
        bool failed = false;
        for (int k = 0; k < 9 && !failed; ++k, now = borg::detail::next_up(now)) {
            exec.tick(now);
            INFO("start " << start << ", now " << now);
            failed = now - start > 1.0;
            CHECK(exec.failed() == failed);
        }
        CHECK(failed);
    }
}

TEST_CASE("a now earlier than the last tick: reported, and no time passes") {
    rtt::reset();
    rtt::logged_executive<rt::clocked> exec;  // timeout 1.0
    exec.start();
    exec.tick(0.0);
    exec.tick(0.8);
    exec.memory().write<rt::keys::seen>(true, 0.8);
    exec.tick(0.3);
    CHECK(exec.time_regressions() == 1);
    CHECK(rtt::lines_starting("time_regression") ==
          strings{"time_regression executive (tick(now) earlier than the last tick, or NaN: no time passes)"});
    CHECK(exec.now() == 0.8);
    CHECK(exec.memory().now() == 0.8);
    CHECK(rtt::ctl.elapsed == std::vector<double>{0.0, 0.8, 0.8});
    CHECK(rtt::ctl.now == std::vector<double>{0.0, 0.8, 0.8});
    CHECK(exec.memory().holds(borg::isnow(rt::mem::seen == true)));  // written "now"
    CHECK(exec.ticks() == 3);  // the tick itself still runs

    exec.tick(std::numeric_limits<double>::quiet_NaN());
    CHECK(exec.time_regressions() == 2);
    CHECK(exec.now() == 0.8);

    exec.tick(1.0);  // elapsed 1.0: not beyond the timeout
    CHECK_FALSE(exec.failed());
    exec.tick(1.2);
    CHECK(exec.failed());
    CHECK(rtt::ctl.elapsed.back() == doctest::Approx(1.2));
    CHECK(exec.time_regressions() == 2);
}
