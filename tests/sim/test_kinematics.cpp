// The drive: straight runs and turns against the times the limits give,
// the velocity and acceleration limits, MOVE, HEAD, VEL2, STOP and E_STOP,
// disabled motors, the watchdog hold, and determinism.
#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include <doctest/doctest.h>

#include "borg/sim/robot.hpp"
#include "borg/sim/world.hpp"

namespace sim = borg::sim;
using sim::deg_to_rad;
using sim::rad_to_deg;

namespace {

const sim::world& empty_world() {
    static const sim::world w;
    return w;
}

sim::robot ready_robot(const sim::robot_options& o = {}) {
    sim::robot r{empty_world(), o};
    r.enable_motors(true);
    return r;
}

}  // namespace

TEST_CASE("kinematics: 1 m forward at 200 mm/s") {
    auto r = ready_robot();
    // Defaults: accel 300 mm/s^2, so 0.667 s to reach 200 mm/s over 66.7 mm,
    // then 933.3 mm at 200 mm/s: 1 m after 5.333 s.
    const double expected = 0.2 / 0.3 + (1.0 - 0.2 * 0.2 / (2 * 0.3)) / 0.2;
    REQUIRE(r.set_velocity(0.2));
    double t_reach = -1;
    for (int i = 0; i != 1000 && t_reach < 0; ++i) {
        r.advance(0.01);
        if (r.odometry().x >= 1.0) t_reach = r.time();
    }
    MESSAGE("1 m at VEL 200: reached x = ", r.odometry().x, " m at t = ", t_reach, " s (expected ", expected, " s)");
    CHECK(t_reach == doctest::Approx(expected).epsilon(0.01));
    CHECK(r.odometry().y == doctest::Approx(0).epsilon(1e-9));
    CHECK(r.odometry().th == 0);
    CHECK(r.velocity() == doctest::Approx(0.2));
    // The true pose moved the same way from the start pose (no noise).
    CHECK(r.true_pose().x == doctest::Approx(r.odometry().x));

    // And at the expected time, 1 m within 5 mm.
    auto r2 = ready_robot();
    r2.set_velocity(0.2);
    r2.advance(expected);
    CHECK(r2.odometry().x == doctest::Approx(1.0).epsilon(0.005));
}

TEST_CASE("kinematics: MOVE 1000 stops at 1 m") {
    auto r = ready_robot();
    REQUIRE(r.move_by(1.0));
    double t_stop = -1;
    for (int i = 0; i != 2000; ++i) {
        r.advance(0.01);
        if (t_stop < 0 && !r.moving() && r.translation() == sim::translation_mode::velocity) t_stop = r.time();
    }
    // SETV 1000 mm/s, accel 300, decel 600: on 1 m the speed peaks where
    // v^2/(2 a) + v^2/(2 d) = 1, at v = 0.632 m/s (below 1 m/s), so t = v/a + v/d.
    const double v = std::sqrt(1.0 / (1 / (2 * 0.3) + 1 / (2 * 0.6)));
    const double expected = v / 0.3 + v / 0.6;
    MESSAGE("MOVE 1000: stopped at x = ", r.odometry().x, " m at t = ", t_stop, " s (ideal ", expected, " s)");
    CHECK(r.odometry().x == doctest::Approx(1.0).epsilon(0.002));
    CHECK(t_stop == doctest::Approx(expected).epsilon(0.05));
    CHECK(r.velocity() == 0);

    // Backwards too.
    REQUIRE(r.move_by(-0.5));
    r.advance(5);
    CHECK(r.odometry().x == doctest::Approx(0.5).epsilon(0.004));
}

TEST_CASE("kinematics: turn 90 degrees with RVEL and with HEAD") {
    SUBCASE("RVEL 45") {
        auto r = ready_robot();
        REQUIRE(r.set_rot_velocity(45 * deg_to_rad));
        // 0.45 s of acceleration at 100 deg/s^2 (10.125 deg), then 45 deg/s:
        // 90 deg after 0.45 + (90 - 10.125) / 45 = 2.225 s.
        const double expected = 0.45 + (90 - 10.125) / 45;
        double t90 = -1;
        for (int i = 0; i != 1000 && t90 < 0; ++i) {
            r.advance(0.01);
            if (r.odometry().th * rad_to_deg >= 90) t90 = r.time();
        }
        MESSAGE("RVEL 45: 90 deg at t = ", t90, " s (expected ", expected, " s)");
        CHECK(t90 == doctest::Approx(expected).epsilon(0.01));
        CHECK(r.rot_velocity() * rad_to_deg == doctest::Approx(45));
        CHECK(r.odometry().x == 0);
        REQUIRE(r.set_rot_velocity(0));
        r.advance(1);
        // Braking at 100 deg/s^2 from 45 deg/s adds 10.1 deg.
        CHECK(r.odometry().th * rad_to_deg == doctest::Approx(90 + 10.125).epsilon(0.01));
        CHECK(r.rot_velocity() == 0);
    }
    SUBCASE("HEAD 90") {
        auto r = ready_robot();
        REQUIRE(r.set_heading(90 * deg_to_rad));
        double t_settle = -1;
        for (int i = 0; i != 500; ++i) {
            r.advance(0.01);
            if (t_settle < 0 && !r.moving()) t_settle = r.time();
        }
        // accel = decel = 100 deg/s^2, max 100 deg/s: a triangle, 2 sqrt(90/100) s.
        const double expected = 2 * std::sqrt(0.9);
        MESSAGE("HEAD 90: heading ", r.odometry().th * rad_to_deg, " deg, settled at t = ", t_settle,
                " s (ideal ", expected, " s)");
        CHECK(r.odometry().th * rad_to_deg == doctest::Approx(90).epsilon(0.005));
        CHECK(t_settle == doctest::Approx(expected).epsilon(0.05));
        // The shortest way: HEAD -80 from 90 turns clockwise through 0.
        REQUIRE(r.set_heading(-80 * deg_to_rad));
        r.advance(0.2);
        CHECK(r.rot_velocity() < 0);
        r.advance(5);
        CHECK(r.odometry().th * rad_to_deg == doctest::Approx(-80).epsilon(0.005));
    }
    SUBCASE("DHEAD") {
        auto r = ready_robot();
        REQUIRE(r.turn_by(-30 * deg_to_rad));
        r.advance(3);
        CHECK(r.odometry().th * rad_to_deg == doctest::Approx(-30).epsilon(0.01));
        REQUIRE(r.turn_by(200 * deg_to_rad));  // to 170 deg
        r.advance(6);
        CHECK(r.odometry().th * rad_to_deg == doctest::Approx(170).epsilon(0.005));
    }
}

TEST_CASE("kinematics: velocities never pass their limits") {
    auto r = ready_robot();
    REQUIRE(r.set_velocity(5.0));
    REQUIRE(r.set_rot_velocity(1000 * deg_to_rad));
    double vmax = 0, wmax = 0;
    for (int i = 0; i != 600; ++i) {
        r.advance(0.01);
        vmax = std::max(vmax, std::fabs(r.velocity()));
        wmax = std::max(wmax, std::fabs(r.rot_velocity()));
    }
    CHECK(vmax == doctest::Approx(1.0));  // SETV default 1000 mm/s
    CHECK(vmax <= 1.0);
    CHECK(wmax == doctest::Approx(100 * deg_to_rad));  // SETRV default 100 deg/s
    CHECK(wmax <= 100 * deg_to_rad + 1e-12);

    // SETV and SETRV lower them at once; they never pass the tops.
    r.set_max_velocity(0.5);
    r.set_max_rot_velocity(20 * deg_to_rad);
    r.advance(3);
    CHECK(r.velocity() == doctest::Approx(0.5));
    CHECK(r.rot_velocity() == doctest::Approx(20 * deg_to_rad));
    r.set_max_velocity(9.0);
    CHECK(r.limits().trans_vel_max == doctest::Approx(2.2));
    r.set_max_rot_velocity(9000 * deg_to_rad);
    CHECK(r.limits().rot_vel_max == doctest::Approx(500 * deg_to_rad));
    // Negative speeds are limited the same way.
    r.set_max_velocity(0.3);
    r.set_velocity(-2);
    r.advance(5);
    CHECK(r.velocity() == doctest::Approx(-0.3));
}

TEST_CASE("kinematics: acceleration limits") {
    auto r = ready_robot();
    r.set_trans_accel(0.5);
    r.set_trans_accel(-0.25);  // deceleration
    r.set_rot_accel(50 * deg_to_rad);
    r.set_rot_accel(-200 * deg_to_rad);
    CHECK(r.limits().trans_accel == doctest::Approx(0.5));
    CHECK(r.limits().trans_decel == doctest::Approx(0.25));
    r.set_trans_accel(0);  // ignored
    CHECK(r.limits().trans_accel == doctest::Approx(0.5));

    const double h = 0.01;
    std::vector<double> v{0}, w{0};
    r.set_velocity(0.8);
    r.set_rot_velocity(60 * deg_to_rad);
    for (int i = 0; i != 300; ++i) {
        r.advance(h);
        v.push_back(r.velocity());
        w.push_back(r.rot_velocity());
    }
    r.set_velocity(-0.4);
    r.set_rot_velocity(0);
    for (int i = 0; i != 600; ++i) {
        r.advance(h);
        v.push_back(r.velocity());
        w.push_back(r.rot_velocity());
    }
    double worst_up = 0, worst_down = 0, worst_rot_up = 0, worst_rot_down = 0;
    for (std::size_t i = 1; i != v.size(); ++i) {
        const double dv = v[i] - v[i - 1];
        const bool growing = std::fabs(v[i]) > std::fabs(v[i - 1]);
        (growing ? worst_up : worst_down) = std::max(growing ? worst_up : worst_down, std::fabs(dv) / h);
        const double dw = w[i] - w[i - 1];
        const bool wgrow = std::fabs(w[i]) > std::fabs(w[i - 1]);
        (wgrow ? worst_rot_up : worst_rot_down) = std::max(wgrow ? worst_rot_up : worst_rot_down, std::fabs(dw) / h);
    }
    CHECK(worst_up <= 0.5 + 1e-9);
    CHECK(worst_up == doctest::Approx(0.5));
    // Crossing zero may take one step of acceleration after the deceleration.
    CHECK(worst_down <= 0.5 + 1e-9);
    CHECK(worst_rot_up * rad_to_deg <= 50 + 1e-6);
    CHECK(worst_rot_down * rad_to_deg == doctest::Approx(200));
    CHECK(v.back() == doctest::Approx(-0.4));
    // 0.8 m/s to 0 at 0.25 m/s^2 takes 3.2 s: after 3 s it still moves forward.
    CHECK(v[300 + 300] > 0);
}

TEST_CASE("kinematics: STOP brakes normally, E_STOP at the top deceleration") {
    auto r = ready_robot();
    r.set_velocity(0.6);
    r.advance(3);
    REQUIRE(r.velocity() == doctest::Approx(0.6));
    const double x0 = r.odometry().x;
    REQUIRE(r.stop());
    r.advance(0.5);
    CHECK(r.velocity() == doctest::Approx(0.3));  // decel 600 mm/s^2
    r.advance(0.6);
    CHECK(r.velocity() == 0);
    CHECK(r.odometry().x - x0 == doctest::Approx(0.6 * 0.6 / (2 * 0.6)).epsilon(0.02));

    r.set_velocity(1.0);
    r.set_rot_velocity(90 * deg_to_rad);
    r.advance(5);
    const double x1 = r.odometry().x;
    r.e_stop();
    CHECK(r.e_stopping());
    CHECK_FALSE(r.set_velocity(0.5));  // ignored until standing
    r.advance(0.11);                   // 1 m/s at 9.999 m/s^2: 0.1 s
    CHECK(r.velocity() == 0);
    CHECK(r.rot_velocity() == 0);
    CHECK_FALSE(r.e_stopping());
    CHECK(r.odometry().x - x1 < 0.06);
    CHECK(r.set_velocity(0.5));
}

TEST_CASE("kinematics: VEL2 wheel mode") {
    auto r = ready_robot();
    REQUIRE(r.set_wheel_velocities(0.1, 0.3));
    CHECK(r.wheel_mode());
    r.advance(3);
    CHECK(r.velocity() == doctest::Approx(0.2));
    // (R - L) / 2 x DiffConvFactor, wheel speeds in mm/s: 100 x 0.0056 rad/s.
    CHECK(r.rot_velocity() == doctest::Approx(100 * 0.0056));
    CHECK(r.wheel_speeds().left == doctest::Approx(0.1));
    CHECK(r.wheel_speeds().right == doctest::Approx(0.3));
    // VEL leaves wheel mode; the rotation keeps the wheels' value.
    REQUIRE(r.set_velocity(0));
    CHECK_FALSE(r.wheel_mode());
    r.advance(2);
    CHECK(r.velocity() == 0);
    CHECK(r.rot_velocity() == doctest::Approx(100 * 0.0056));
}

TEST_CASE("kinematics: disabled motors ignore motion commands") {
    sim::robot r{empty_world()};
    CHECK_FALSE(r.motors_enabled());
    CHECK_FALSE(r.set_velocity(0.3));
    CHECK_FALSE(r.move_by(1));
    CHECK_FALSE(r.set_heading(1));
    r.advance(2);
    CHECK(r.odometry() == sim::pose2{});
    r.enable_motors(true);
    r.advance(1);
    CHECK(r.odometry() == sim::pose2{});  // nothing was kept
    REQUIRE(r.set_velocity(1.0));
    r.advance(4);
    REQUIRE(r.velocity() == doctest::Approx(1.0));
    r.enable_motors(false);  // brakes at the top deceleration
    r.advance(0.11);
    CHECK(r.velocity() == 0);
}

TEST_CASE("kinematics: hold (the watchdog) stops and resumes") {
    auto r = ready_robot();
    r.set_velocity(0.3);
    r.set_heading(45 * deg_to_rad);
    r.advance(0.5);
    r.hold(true);
    r.advance(1.0);
    CHECK(r.velocity() == 0);
    CHECK(r.rot_velocity() == 0);
    const double th = r.odometry().th;
    CHECK(th < 45 * deg_to_rad);
    r.hold(false);
    r.advance(3);
    CHECK(r.velocity() == doctest::Approx(0.3));
    CHECK(r.odometry().th * rad_to_deg == doctest::Approx(45).epsilon(0.005));
}

TEST_CASE("kinematics: the same total time gives the same motion") {
    const auto drive = [](double piece, double total) {
        auto r = ready_robot();
        r.set_velocity(0.4);
        r.set_rot_velocity(20 * deg_to_rad);
        const auto n = static_cast<int>(std::lround(total / piece));
        for (int i = 0; i != n; ++i) r.advance(piece);
        return r.odometry();
    };
    const auto a = drive(0.1, 6.0);
    CHECK(drive(0.02, 6.0) == a);
    CHECK(drive(0.025, 6.0) == a);
    CHECK(drive(6.0, 6.0) == a);
    CHECK(a.x > 0.5);
}

TEST_CASE("kinematics: noise is off by default and seeded when on") {
    sim::world w;
    w.start = {2, 3, 0.5};
    const auto drive = [&](bool noise, std::uint64_t seed) {
        sim::robot_options o;
        o.noise.enabled = noise;
        o.noise.seed = seed;
        sim::robot r{w, o};
        r.enable_motors(true);
        r.set_velocity(0.5);
        r.set_rot_velocity(10 * deg_to_rad);
        r.advance(10);
        return r;
    };
    const auto quiet = drive(false, 1);
    // Without noise the true pose is the odometry seen from the start pose.
    const auto expect = w.start.to_world(quiet.odometry().position());
    CHECK(quiet.true_pose().x == doctest::Approx(expect.x));
    CHECK(quiet.true_pose().y == doctest::Approx(expect.y));
    CHECK(quiet.true_pose().th == doctest::Approx(sim::normalize_angle(w.start.th + quiet.odometry().th)));

    const auto a = drive(true, 7), b = drive(true, 7), c = drive(true, 8);
    CHECK(a.true_pose() == b.true_pose());
    CHECK_FALSE(a.true_pose() == c.true_pose());
    // The odometry does not see the slip; the true pose strays a little.
    CHECK(a.odometry() == quiet.odometry());
    CHECK(sim::distance(a.true_pose().position(), quiet.true_pose().position()) > 1e-4);
    CHECK(sim::distance(a.true_pose().position(), quiet.true_pose().position()) < 0.5);
}

TEST_CASE("kinematics: the battery drains slowly") {
    auto r = ready_robot();
    CHECK(r.battery() == doctest::Approx(13.0));
    r.set_velocity(0.5);
    for (int i = 0; i != 600; ++i) r.advance(1.0);  // 10 minutes
    const double after = r.battery();
    MESSAGE("battery after 10 min of driving: ", after, " V");
    CHECK(after < 13.0);
    CHECK(after > 12.5);
    r.set_battery_override(11.5);
    CHECK(r.battery() == 11.5);
    r.set_battery_override(0);
    CHECK(r.battery() == after);
}
