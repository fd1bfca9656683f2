// An executive drives the simulated Pioneer through the body: a behavior
// whose implementation says pioneer.act(MOVEFORWARD, ...) until
// m.isnow(robot.x >= 1.0) holds, and one that turns until the heading
// passes 90 degrees; in-process, on simulated time.
#include <cmath>
#include <numbers>

#include <doctest/doctest.h>

#include "behaviors.hpp"
#include "borg/body/body_controller.hpp"
#include "borg/executive.hpp"
#include "client_test_util.hpp"

using namespace client_test;
using namespace borg::body::actions;

// The implementations of tests/body_client/behaviors.config.
struct bc::drive_to_one_meter_1 {
    void update(auto& ctx) { ctx.body().pioneer(0).act(MOVEFORWARD, 0.3); }
};
struct bc::turn_a_quarter_1 {
    void update(auto& ctx) {
        auto& pioneer = ctx.body().pioneer(0);
        pioneer.act(MOVEFORWARD, 0.0);
        pioneer.act(TURNLEFT, 0.4);
    }
};

namespace {

/// Ticks the executive every 10 ms of simulated time until its root is no
/// longer running (at most `limit` s), then stops the robot and lets it
/// settle for 2 s. Returns the simulated time the root took.
template <class Exec, class Body>
double run_until_done(sim_rig& r, Exec& exec, Body& b, double limit) {
    const double start = r.t;
    exec.start({});
    for (int i = 0; i != static_cast<int>(limit / 0.01) && exec.status() == borg::status::running; ++i) {
        r.step(0.01);
        b.update(exec.memory());
        exec.tick(b.now());
    }
    const double took = r.t - start;
    b.pioneer(0).stop();  // a finished behavior leaves its last set point: stop the robot
    for (int i = 0; i != 200; ++i) {
        r.step(0.01);
        b.update(exec.memory());
    }
    return took;
}

}  // namespace

TEST_CASE("executive: MOVEFORWARD until m.isnow(robot.x >= 1.0)") {
    sim_rig r{{.enable_motors = true}};
    REQUIRE(r.connect());
    body::body_controller b{r.conn};
    borg::executive<bc::drive_to_one_meter, decltype(b)> exec{b};

    const double took = run_until_done(r, exec, b, 20.0);
    CHECK(exec.status() == borg::status::finished);
    CHECK_FALSE(exec.failed());
    CHECK(took > 3.0);  // 1 m at 0.3 m/s, accelerating first
    CHECK(took < 5.0);
    // Stopped within tolerance: the 0.3 m/s it had, braked at 0.6 m/s^2, and a cycle of latency.
    const double x = *exec.memory().value<"robot.x">();
    CHECK(x >= 1.0);
    CHECK(x < 1.2);
    CHECK(std::fabs(*exec.memory().value<"robot.y">()) < 0.02);
    CHECK(r.bot.velocity() == doctest::Approx(0.0));
    CHECK(r.bot.odometry().x == doctest::Approx(x).epsilon(0.01));
}

TEST_CASE("executive: TURNLEFT until the heading passes 90 degrees") {
    sim_rig r{{.enable_motors = true}};
    REQUIRE(r.connect());
    body::body_controller b{r.conn};
    borg::executive<bc::turn_a_quarter, decltype(b)> exec{b};

    const double took = run_until_done(r, exec, b, 20.0);
    CHECK(exec.status() == borg::status::finished);
    CHECK(took < 6.0);
    const double th = *exec.memory().value<"robot.th">();
    CHECK(th >= std::numbers::pi / 2);
    CHECK(th < std::numbers::pi / 2 + 0.25);
    CHECK(std::fabs(*exec.memory().value<"robot.x">()) < 0.02);
    CHECK(r.bot.rot_velocity() == doctest::Approx(0.0));
}
