// What the selectors learn: finished without the failed flag is a success,
// stopped with it a failure, stopped by the parent before either nothing.
#include "implementations.hpp"

#include <doctest/doctest.h>

TEST_CASE("selector feedback: success, failure, and no lesson when the parent stops it first") {
    rtt::reset();
    rtt::logged_executive<rt::learn_parent> exec;
    auto& m = exec.memory();
    auto stats = [&]() -> const borg::select::arm_stats& {
        return exec.selector<rt::learner>().stats(0);
    };
    auto student = [&] { return exec.find("learn_parent/student"); };
    exec.start();
    exec.tick(0.0);
    REQUIRE(student()->status == borg::status::running);
    CHECK(stats().plays == 0);

    // 1. finished without the failed flag: a success of 1 s
    m.write<rt::keys::learn_done>(true, 1.0);
    exec.tick(1.0);
    REQUIRE(student()->status == borg::status::finished);
    CHECK(stats().plays == 1);
    CHECK(stats().successes == 1);
    CHECK(stats().durations.mean == doctest::Approx(1.0));

    // 2. stopped with the failed flag (its exception, stop_on_exception): a failure
    m.write<rt::keys::learn_done>(false, 2.0);
    rtt::ctl.restart_student = true;
    exec.tick(2.0);
    exec.tick(3.0);
    REQUIRE(student()->status == borg::status::running);
    m.write<rt::keys::learn_boom>(true, 4.0);
    exec.tick(4.0);
    REQUIRE(student()->status == borg::status::stopped);
    REQUIRE(student()->failed);
    CHECK(stats().plays == 2);
    CHECK(stats().successes == 1);
    CHECK(stats().durations.mean == doctest::Approx((1.0 + 100.0) / 2));  // a failure counts as the timeout

    // 3. stopped by its parent before it finished or failed: no lesson
    m.write<rt::keys::learn_boom>(false, 5.0);
    rtt::ctl.restart_student = true;
    exec.tick(5.0);
    exec.tick(6.0);
    REQUIRE(student()->status == borg::status::running);
    rtt::ctl.stop_student = true;
    exec.tick(7.0);
    REQUIRE(student()->status == borg::status::stopped);
    REQUIRE_FALSE(student()->failed);
    CHECK(stats().plays == 2);

    // 4. restarted while running, without the flag: no lesson either
    rtt::ctl.restart_student = true;
    exec.tick(8.0);
    exec.tick(9.0);
    REQUIRE(student()->status == borg::status::running);
    rtt::ctl.restart_student = true;
    exec.tick(10.0);
    CHECK(student()->status == borg::status::idle);
    CHECK(stats().plays == 2);

    // 5. timed out (the failed flag), then stopped by its parent: a failure
    exec.tick(11.0);
    REQUIRE(student()->status == borg::status::running);
    exec.tick(200.0);
    REQUIRE(student()->failed);
    REQUIRE(student()->status == borg::status::running);
    CHECK(stats().plays == 2);  // the flag alone teaches nothing yet
    rtt::ctl.stop_student = true;
    exec.tick(201.0);
    CHECK(student()->status == borg::status::stopped);
    CHECK(stats().plays == 3);
    CHECK(stats().successes == 1);

    SUBCASE("the root stopped by the executive without the flag: no lesson") {
        rtt::logged_executive<rt::learner> root;
        root.start();
        root.tick(0.0);
        root.tick(1.0);
        root.stop();
        CHECK(root.selector<rt::learner>().stats(0).plays == 0);
        root.start();
        root.tick(1.5);
        root.start();  // started again while running: stopped first, no lesson
        CHECK(root.selector<rt::learner>().stats(0).plays == 0);
        root.start();
        root.memory().write<rt::keys::learn_done>(true, 2.0);
        root.tick(2.0);
        CHECK(root.selector<rt::learner>().stats(0).plays == 1);
        CHECK(root.selector<rt::learner>().stats(0).successes == 1);
    }
}

TEST_CASE("round_robin alternates on restart; fixed always chooses its choice") {
    rtt::reset();
    {
        rtt::logged_executive<rt::once> exec;
        for (const char* expected : {"once_a", "once_b", "once_a", "once_b"}) {
            exec.start();
            CHECK(exec.find("once")->implementation == expected);
        }
        CHECK(rtt::lines_starting("start once [") ==
              std::vector<std::string>{"start once [once_a]", "start once [once_b]", "start once [once_a]",
                                       "start once [once_b]"});
    }
    {
        rtt::logged_executive<rt::pick> exec;
        exec.start();
        CHECK(exec.root().implementation_name() == "pick_a");
        exec.selector<rt::pick>().policy().choice = 1;
        for (int i = 0; i != 3; ++i) {
            exec.start();
            CHECK(exec.root().implementation_name() == "pick_b");
            CHECK(exec.root().implementation_index() == 1);
        }
    }
}
