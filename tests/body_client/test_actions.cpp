// act() beyond driving at a speed: MOVE, DHEAD, HEAD, the limits (SETV,
// SETA, SETRV, SETRA) and every gripper command the simulated Pioneer
// models. First the merger's rules, one case each (what goes out, and how
// often); then each request through body_controller against the simulated
// Pioneer in-process on simulated time, checked on the simulator's true
// state (borg::sim::robot) and on the memory keys the SIPs write.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <string_view>
#include <utility>
#include <vector>

#include <doctest/doctest.h>

#include "behaviors.hpp"
#include "borg/body/body_controller.hpp"
#include "borg/body/pioneer_commands.hpp"
#include "borg/memory.hpp"
#include "client_test_util.hpp"

using namespace client_test;
using namespace borg::body::actions;

namespace {

constexpr double pi = std::numbers::pi;
constexpr double deg = pi / 180.0;

struct out_cmd {
    std::uint8_t number;
    bool has_int;
    std::int16_t value;
    friend bool operator==(const out_cmd&, const out_cmd&) = default;
};

out_cmd of(arcos::command c) { return {static_cast<std::uint8_t>(c), false, 0}; }
out_cmd of(arcos::command c, std::int16_t v) { return {static_cast<std::uint8_t>(c), true, v}; }
out_cmd grip(arcos::gripper_command g) { return of(arcos::command::gripper, static_cast<std::int16_t>(g)); }

using cmds = std::vector<out_cmd>;

/// One emit() at `now`, as (command, argument).
cmds emit(body::command_merger& m, double now) {
    cmds out;
    m.emit(now, arcos::p3dx_sh, [&](const arcos::packet& p) {
        const auto c = arcos::parse_command(p.view());
        out.push_back({c.number, c.has_int, c.value});
    });
    return out;
}

/// Every emit() of the cycles from `from` to `to` (s, every 0.1 s), together.
cmds emit_cycles(body::command_merger& m, double from, double to) {
    cmds all;
    for (int k = 0; from + k * 0.1 <= to + 1e-9; ++k) {
        const auto one = emit(m, from + k * 0.1);
        all.insert(all.end(), one.begin(), one.end());
    }
    return all;
}

std::size_t count(const cmds& c, arcos::command n) {
    return static_cast<std::size_t>(
        std::count_if(c.begin(), c.end(), [&](const out_cmd& x) { return x.number == static_cast<std::uint8_t>(n); }));
}

}  // namespace

namespace doctest {
template <>
struct StringMaker<out_cmd> {
    static String convert(const out_cmd& s) {
        return String("{") + toString(static_cast<int>(s.number)) + (s.has_int ? String(" ") + toString(s.value) : "") +
               "}";
    }
};
}  // namespace doctest

// ------------------------------------------------------------------ the merger's rules

TEST_CASE("merger: MOVE goes out once and is never re-sent; the keep-alive is PULSE while it runs") {
    body::command_merger m;
    CHECK(m.act(MOVE, 0.5));
    CHECK(m.move_pending());
    // Entering velocity mode says the rotation too (RVEL 0), as any first motion request does.
    CHECK(emit(m, 0.0) == cmds{of(arcos::command::move, 500), of(arcos::command::rvel, 0)});
    CHECK_FALSE(m.move_pending());
    // Two seconds of cycles: the rotation set point is the keep-alive, never MOVE again.
    const auto later = emit_cycles(m, 0.1, 2.0);
    CHECK(count(later, arcos::command::move) == 0);
    CHECK(count(later, arcos::command::vel) == 0);  // a VEL would cancel the MOVE
    CHECK(count(later, arcos::command::rvel) == 4);  // 0.5, 1.0, 1.5, 2.0
    // A MOVE with no set point at all (the rotation a one-shot too): PULSE keeps the watchdog.
    m.act(DHEAD, 0.2);
    CHECK(emit(m, 2.1) == cmds{of(arcos::command::dhead, 11)});
    const auto idle = emit_cycles(m, 2.2, 3.1);
    CHECK(idle == cmds{of(arcos::command::pulse), of(arcos::command::pulse)});  // 2.6 and 3.1
}

TEST_CASE("merger: MOVE and VEL share the translation channel: the latest in a cycle wins") {
    body::command_merger m;
    SUBCASE("MOVE, then VEL") {
        m.act(MOVE, 0.5);
        m.act(MOVEFORWARD, 0.2);
        CHECK(emit(m, 0.0) == cmds{of(arcos::command::vel, 200), of(arcos::command::rvel, 0)});
        CHECK(count(emit_cycles(m, 0.1, 2.0), arcos::command::move) == 0);
    }
    SUBCASE("VEL, then MOVE") {
        m.act(MOVEFORWARD, 0.2);
        m.act(MOVE, -0.25);
        CHECK(emit(m, 0.0) == cmds{of(arcos::command::move, -250), of(arcos::command::rvel, 0)});
    }
    SUBCASE("after a MOVE, the same VEL as before it goes out again") {
        m.act(MOVEFORWARD, 0.2);
        (void)emit(m, 0.0);
        m.act(MOVE, 0.3);
        CHECK(emit(m, 0.1) == cmds{of(arcos::command::move, 300)});
        m.act(MOVEFORWARD, 0.2);
        CHECK(emit(m, 0.2) == cmds{of(arcos::command::vel, 200)});
    }
    SUBCASE("two MOVEs in a cycle: the second, not their sum") {
        m.act(MOVE, 0.5);
        m.act(MOVE, 0.1);
        CHECK(emit(m, 0.0) == cmds{of(arcos::command::move, 100), of(arcos::command::rvel, 0)});
    }
    SUBCASE("each call is a new MOVE: asked in every cycle, it goes out in every cycle") {
        m.act(MOVE, 0.5);
        (void)emit(m, 0.0);
        m.act(MOVE, 0.5);
        CHECK(emit(m, 0.1) == cmds{of(arcos::command::move, 500)});
    }
}

TEST_CASE("merger: DHEAD goes out once; the keep-alive re-sends only the translation set point") {
    body::command_merger m;
    m.act(MOVEFORWARD, 0.2);
    CHECK(emit(m, 0.0) == cmds{of(arcos::command::vel, 200), of(arcos::command::rvel, 0)});
    CHECK(m.act(DHEAD, pi / 2));
    CHECK(emit(m, 0.1) == cmds{of(arcos::command::dhead, 90)});
    const auto later = emit_cycles(m, 0.2, 2.1);
    CHECK(count(later, arcos::command::dhead) == 0);
    CHECK(count(later, arcos::command::rvel) == 0);  // an RVEL would end the turn
    CHECK(count(later, arcos::command::vel) == 4);   // 0.6, 1.1, 1.6, 2.1
    for (const auto& c : later) CHECK(c == of(arcos::command::vel, 200));

    SUBCASE("two DHEADs in a cycle: the second; a rate after it in the cycle wins") {
        m.act(DHEAD, pi / 2);
        m.act(DHEAD, -pi / 4);
        CHECK(emit(m, 2.2) == cmds{of(arcos::command::dhead, -45)});
        m.act(DHEAD, pi / 2);
        m.act(TURNLEFT, 0.1);
        CHECK(emit(m, 2.3) == cmds{of(arcos::command::rvel, 6)});
    }
    SUBCASE("a HEAD after a DHEAD goes out, and is a set point again") {
        m.act(HEADING, pi);
        CHECK(emit(m, 2.2) == cmds{of(arcos::command::head, 180)});
        CHECK(count(emit_cycles(m, 2.3, 2.7), arcos::command::head) == 1);  // re-sent at 2.7
    }
}

TEST_CASE("merger: a MOVE while holding a heading: the keep-alive re-sends HEAD, never MOVE") {
    body::command_merger m;
    m.act(HEADING, pi / 2);
    m.act(MOVE, 1.0);
    CHECK(emit(m, 0.0) == cmds{of(arcos::command::move, 1000), of(arcos::command::head, 90)});
    const auto later = emit_cycles(m, 0.1, 1.0);
    CHECK(later == cmds{of(arcos::command::head, 90), of(arcos::command::head, 90)});
}

TEST_CASE("merger: STOP, E_STOP and wheels drop a MOVE or DHEAD not yet sent") {
    body::command_merger m;
    SUBCASE("STOP") {
        m.act(MOVE, 0.5);
        m.act(DHEAD, 0.5);
        m.act(STOP);
        CHECK_FALSE(m.move_pending());
        CHECK(emit(m, 0.0) == cmds{of(arcos::command::stop), of(arcos::command::vel, 0), of(arcos::command::rvel, 0)});
    }
    SUBCASE("E_STOP") {
        m.act(MOVE, 0.5);
        m.e_stop();
        const auto first = emit(m, 0.0);
        CHECK(first.front() == of(arcos::command::e_stop));
        CHECK(count(first, arcos::command::move) == 0);
    }
    SUBCASE("wheels") {
        m.act(MOVE, 0.5);
        m.set_wheels(0.1, 0.1);
        CHECK(emit(m, 0.0) == cmds{of(arcos::command::vel2, static_cast<std::int16_t>((5 << 8) | 5))});
    }
}

TEST_CASE("merger: a new session re-sends set points and limits, not a one-shot already sent") {
    body::command_merger m;
    m.act(SETV, 0.4);
    m.act(MOVE, 0.5);
    CHECK(emit(m, 0.0) == cmds{of(arcos::command::setv, 400), of(arcos::command::move, 500), of(arcos::command::rvel, 0)});
    m.new_session();
    CHECK(emit(m, 5.0) == cmds{of(arcos::command::setv, 400), of(arcos::command::rvel, 0)});
    // One asked before the session began, not sent yet: it goes out in the new one.
    m.act(DHEAD, 0.5);
    m.new_session();
    CHECK(emit(m, 10.0) == cmds{of(arcos::command::setv, 400), of(arcos::command::dhead, 29)});
}

TEST_CASE("merger: each limit is a channel, sent when it changes, never as a keep-alive") {
    body::command_merger m;
    for (int k = 0; k != 3; ++k) {  // asked in every cycle: sent once
        CHECK(m.act(SETV, 0.25));
        CHECK(m.act(SETA, 0.1));      // acceleration
        CHECK(m.act(SETA, -0.2));     // deceleration: a channel of its own
        CHECK(m.act(SETRV, 20 * deg));
        CHECK(m.act(SETRA, 30 * deg));
        CHECK(m.act(SETRA, -40 * deg));
        const auto out = emit(m, k * 0.1);
        if (k == 0) {
            CHECK(out == cmds{of(arcos::command::setv, 250), of(arcos::command::seta, 100), of(arcos::command::seta, -200),
                              of(arcos::command::setrv, 20), of(arcos::command::setra, 30),
                              of(arcos::command::setra, -40)});
        } else {
            CHECK(out.empty());
        }
    }
    // The same in whole units is no change; another value is.
    m.set_max_velocity(0.2504);
    CHECK(emit(m, 0.3).empty());
    m.set_max_velocity(0.3);
    m.set_rot_deceleration(50 * deg);
    CHECK(emit(m, 0.4) == cmds{of(arcos::command::setv, 300), of(arcos::command::setra, -50)});
    // Never re-sent by the keep-alive: three seconds of PULSE only.
    const auto idle = emit_cycles(m, 0.5, 3.5);
    CHECK(count(idle, arcos::command::setv) == 0);
    CHECK(count(idle, arcos::command::seta) == 0);
    CHECK(count(idle, arcos::command::pulse) == 6);
}

TEST_CASE("merger: one cycle sends STOP, ENABLE, limits, motion, grip pressure, paddles, lift") {
    body::command_merger m;
    m.act(LIFT_UP);
    m.act(CLOSE);
    m.act(GRIP_PRESSURE, 0.3);
    m.act(MOVE, 0.5);
    m.act(SETV, 0.2);
    m.act(MOTORS_ON);
    m.stop();
    m.act(DHEAD, pi / 2);  // a motion request after the STOP cancels it
    m.stop();              // and this one stands
    m.act(MOVE, 0.5);      // ... until this motion request
    CHECK(emit(m, 0.0) == cmds{of(arcos::command::enable, 1), of(arcos::command::setv, 200),
                               of(arcos::command::move, 500), of(arcos::command::rvel, 0),
                               grip(arcos::gripper_command::pressure), of(arcos::command::gripperval, 15),
                               grip(arcos::gripper_command::close), grip(arcos::gripper_command::lift_up)});
    m.stop();
    m.act(MOTORS_OFF);
    CHECK(emit(m, 0.1) == cmds{of(arcos::command::stop), of(arcos::command::enable, 0), of(arcos::command::vel, 0)});
}

TEST_CASE("merger: GRIP_PRESSURE is a setting; LIFT_CARRY a one-shot of the lift channel") {
    body::command_merger m;
    CHECK(m.act(GRIP_PRESSURE, 0.3));
    CHECK(m.act(LIFT_CARRY, -0.5));
    CHECK(emit(m, 0.0) == cmds{grip(arcos::gripper_command::pressure), of(arcos::command::gripperval, 15),
                               grip(arcos::gripper_command::lift_carry), of(arcos::command::gripperval, -25)});
    // Asked again at once: the pressure did not change; the lift runs again (each request is one).
    m.act(GRIP_PRESSURE, 0.3);
    m.act(LIFT_CARRY, -0.5);
    CHECK(emit(m, 0.1) == cmds{grip(arcos::gripper_command::lift_carry), of(arcos::command::gripperval, -25)});
    // Not asked: nothing re-sent, ever.
    const auto idle = emit_cycles(m, 0.2, 2.0);
    CHECK(count(idle, arcos::command::gripper) == 0);
    CHECK(count(idle, arcos::command::gripperval) == 0);
    // A LIFT_UP after it in the cycle replaces it in the channel.
    m.act(LIFT_CARRY, 1.0);
    m.act(LIFT_UP);
    CHECK(emit(m, 2.1) == cmds{grip(arcos::gripper_command::lift_up)});
}

TEST_CASE("merger: refused requests say which action and why, and leave the channel as it was") {
    body::command_merger m;
    CHECK(m.last_refusal().empty());
    CHECK(m.act(MOVE, 0.5));
    CHECK(m.act(SETV, 0.3));
    const auto refused = [&](body::pioneer_action a, double v, std::string_view why) {
        CAPTURE(borg::body::to_string(a));
        CAPTURE(v);
        CHECK_FALSE(m.act(a, v));
        CHECK(m.last_refusal().action == borg::body::to_string(a));
        CHECK(m.last_refusal().reason.find(why) != std::string_view::npos);
    };
    refused(MOVE, body::command_merger::none, "no distance");
    refused(MOVE, 40.0, "32.767 m");
    refused(MOVE, INFINITY, "infinite");
    refused(DHEAD, 200 * deg, "180 degrees");
    refused(DHEAD, body::command_merger::none, "no angle");
    refused(SETV, -0.1, "not negative");
    refused(SETRV, -0.1, "not negative");
    refused(SETV, 40.0, "32767");
    refused(SETA, 0.0, "rounds to 0");
    refused(SETA, 0.0004, "rounds to 0");
    refused(SETRA, 0.0, "rounds to 0");
    refused(GRIP_PRESSURE, 6.0, "5.1 s");
    refused(GRIP_PRESSURE, -1.0, "not negative");
    refused(LIFT_CARRY, 0.005, "rounds to 0");
    refused(HEADING, body::command_merger::none, "no heading");
    CHECK(std::string_view{m.last_refusal().text().c_str()} == "HEADING: no heading given (rad)");
    CHECK_FALSE(m.set_deceleration(-1.0));  // the typed calls take a magnitude
    CHECK(m.last_refusal().text().view().starts_with("SETA: "));
    // What was asked before stands: MOVE 500 and SETV 300, nothing else.
    CHECK(emit(m, 0.0) == cmds{of(arcos::command::setv, 300), of(arcos::command::move, 500), of(arcos::command::rvel, 0)});
    // The typed calls that return nothing ignore a value that is not a number, and say so.
    m.set_velocity(0.1, NAN);
    CHECK(m.last_refusal().text().view() == "set_rotation: the rate is not a number");
    m.set_wheels(INFINITY, 0.0);
    CHECK(m.last_refusal().text().view() == "set_wheels: a wheel speed is not a number");
    // DHEAD of exactly 180 degrees is a turn (either way).
    CHECK(m.act(DHEAD, pi));
    CHECK(emit(m, 0.1) == cmds{of(arcos::command::vel, 100), of(arcos::command::dhead, 180)});
}

// ------------------------------------------------------------------ against the simulated Pioneer

namespace {

using pioneer_memory = borg::memory<bc::memory_schema>;

/// Runs the rig and the body for dt of simulated time, a tick every 10 ms:
/// each(i) is what the behaviors ask in tick i, then the body's update
/// (SIPs into memory, the merged requests out), then 10 ms pass.
template <class Body, class Each>
void run(sim_rig& r, Body& b, pioneer_memory& m, double dt, Each&& each) {
    const int n = static_cast<int>(dt / 0.01 + 0.5);
    for (int i = 0; i != n; ++i) {
        each(i);
        b.update(m);
        r.step(0.01);
    }
}
template <class Body>
void run(sim_rig& r, Body& b, pioneer_memory& m, double dt) {
    run(r, b, m, dt, [](int) {});
}

/// A sampled speed, and the ramp it followed.
struct ramp_probe {
    std::vector<double> t, v;
    void sample(double at, double value) {
        t.push_back(at);
        v.push_back(value);
    }
    /// The mean slope from the first sample above `lo` to the last below `hi` (magnitudes).
    double slope(double lo, double hi) const {
        std::size_t a = t.size(), z = t.size();
        for (std::size_t i = 0; i != t.size(); ++i) {
            const double x = std::fabs(v[i]);
            if (x > lo && x < hi) {
                if (a == t.size()) a = i;
                z = i;
            }
        }
        if (a == t.size() || z <= a) return 0.0;
        return std::fabs(v[z] - v[a]) / (t[z] - t[a]);
    }
};

double travelled(const sim::robot& bot, const borg::sim::pose2& from) {
    return std::hypot(bot.true_pose().x - from.x, bot.true_pose().y - from.y);
}

}  // namespace

TEST_CASE("sim: MOVE 0.5 drives about 0.5 m and stops; MOVE goes out once") {
    sim_rig r{{.enable_motors = true}};
    REQUIRE(r.connect());
    body::body_controller b{r.conn};
    pioneer_memory m;
    auto& pioneer = b.pioneer(0);
    run(r, b, m, 0.3);
    const auto from = r.bot.true_pose();
    const std::size_t mark = r.log.all.size();
    double vmax = 0;
    REQUIRE(pioneer.act(MOVE, 0.5));
    run(r, b, m, 6.0, [&](int) { vmax = std::max(vmax, r.bot.velocity()); });
    CHECK(travelled(r.bot, from) == doctest::Approx(0.5).epsilon(0.01));
    CHECK(r.bot.true_pose().th == doctest::Approx(from.th));
    CHECK(r.bot.velocity() == 0.0);
    CHECK(vmax > 0.2);
    CHECK(*m.value<"robot.x">() == doctest::Approx(0.5).epsilon(0.01));  // the SIPs' odometry agrees
    CHECK(*m.value<"robot.vel">() == 0.0);
    const auto moves = r.log.of(arcos::command::move, mark);
    REQUIRE(moves.size() == 1);
    CHECK(moves[0].value == 500);
    CHECK(r.log.count(arcos::command::vel, mark) == 0);
    CHECK(r.log.count(arcos::command::pulse, mark) + r.log.count(arcos::command::rvel, mark) >= 10);  // kept alive
    CHECK_FALSE(r.server.watchdog_expired());

    SUBCASE("with SETV in the same cycle, the MOVE keeps under it") {
        const auto from2 = r.bot.true_pose();
        vmax = 0;
        REQUIRE(pioneer.act(SETV, 0.2));
        REQUIRE(pioneer.act(MOVE, -0.3));
        run(r, b, m, 6.0, [&](int) { vmax = std::max(vmax, std::fabs(r.bot.velocity())); });
        CHECK(travelled(r.bot, from2) == doctest::Approx(0.3).epsilon(0.02));
        CHECK(r.bot.true_pose().x < from2.x);  // backwards
        CHECK(vmax <= 0.2 + 1e-9);
        CHECK(vmax > 0.15);
    }
}

TEST_CASE("sim: DHEAD 90 degrees turns about 90 degrees, once") {
    sim_rig r{{.enable_motors = true}};
    REQUIRE(r.connect());
    body::body_controller b{r.conn};
    pioneer_memory m;
    auto& pioneer = b.pioneer(0);
    run(r, b, m, 0.3);
    const double th0 = r.bot.true_pose().th;
    const std::size_t mark = r.log.all.size();
    REQUIRE(pioneer.act(DHEAD, pi / 2));
    run(r, b, m, 4.0);
    CHECK(borg::sim::normalize_angle(r.bot.true_pose().th - th0) == doctest::Approx(pi / 2).epsilon(0.01));
    // Five more seconds of keep-alive: it does not turn again.
    run(r, b, m, 5.0);
    CHECK(borg::sim::normalize_angle(r.bot.true_pose().th - th0) == doctest::Approx(pi / 2).epsilon(0.01));
    CHECK(r.bot.rot_velocity() == 0.0);
    CHECK(*m.value<"robot.th">() == doctest::Approx(pi / 2).epsilon(0.01));
    const auto turns = r.log.of(arcos::command::dhead, mark);
    REQUIRE(turns.size() == 1);
    CHECK(turns[0].value == 90);
    CHECK(r.log.count(arcos::command::rvel, mark) == 0);
    CHECK(travelled(r.bot, {0, 0, 0}) < 1e-9);  // on the spot
    CHECK_FALSE(r.server.watchdog_expired());
}

TEST_CASE("sim: HEAD turns to the heading and holds it while it is re-sent") {
    sim_rig r{{.enable_motors = true}};
    REQUIRE(r.connect());
    body::body_controller b{r.conn};
    pioneer_memory m;
    auto& pioneer = b.pioneer(0);
    const std::size_t mark = r.log.all.size();
    run(r, b, m, 5.0, [&](int) { pioneer.act(HEADING, -pi / 2); });  // asked in every tick: a set point
    CHECK(r.bot.true_pose().th == doctest::Approx(-pi / 2).epsilon(0.01));
    CHECK(*m.value<"robot.th">() == doctest::Approx(-pi / 2).epsilon(0.01));
    CHECK(r.bot.rot_velocity() == 0.0);
    const auto heads = r.log.of(arcos::command::head, mark);
    CHECK(heads.size() >= 8);  // the first, then the keep-alive every 0.5 s
    CHECK(heads.size() <= 12);
    for (const auto& h : heads) CHECK(h.value == 270);
}

TEST_CASE("sim: SETV caps the speed a later VEL reaches; raising it lets VEL through") {
    sim_rig r{{.enable_motors = true}};
    REQUIRE(r.connect());
    body::body_controller b{r.conn};
    pioneer_memory m;
    auto& pioneer = b.pioneer(0);
    const std::size_t mark = r.log.all.size();
    double vmax = 0;
    run(r, b, m, 4.0, [&](int i) {
        pioneer.act(SETV, 0.25);                  // asked in every tick: sent once
        if (i >= 20) pioneer.act(MOVEFORWARD, 0.8);  // VEL from 0.2 s on
        vmax = std::max(vmax, r.bot.velocity());
    });
    CHECK(vmax <= 0.25 + 1e-9);
    CHECK(r.bot.velocity() == doctest::Approx(0.25));
    CHECK(*m.value<"robot.vel">() == doctest::Approx(0.25).epsilon(0.02));
    CHECK(r.bot.limits().trans_vel_max == doctest::Approx(0.25));
    CHECK(r.log.count(arcos::command::setv, mark) == 1);
    run(r, b, m, 3.0, [&](int) {
        pioneer.set_max_velocity(1.0);
        pioneer.act(MOVEFORWARD, 0.8);
    });
    CHECK(r.bot.velocity() == doctest::Approx(0.8));
    CHECK(r.log.count(arcos::command::setv, mark) == 2);
}

TEST_CASE("sim: SETA changes how fast the speed ramps up, and down") {
    const auto ramps = [](bool set) {
        sim_rig r{{.enable_motors = true}};
        REQUIRE(r.connect());
        body::body_controller b{r.conn};
        pioneer_memory m;
        auto& pioneer = b.pioneer(0);
        if (set) {
            REQUIRE(pioneer.act(SETA, 0.1));    // acceleration, m/s^2
            REQUIRE(pioneer.act(SETA, -0.2));   // deceleration
        }
        ramp_probe up, down;
        run(r, b, m, 5.0, [&](int) {
            pioneer.act(MOVEFORWARD, 0.3);
            up.sample(r.bot.time(), r.bot.velocity());
        });
        CHECK(r.bot.velocity() == doctest::Approx(0.3));
        run(r, b, m, 3.0, [&](int) {
            pioneer.act(MOVEFORWARD, 0.0);
            down.sample(r.bot.time(), r.bot.velocity());
        });
        CHECK(r.bot.velocity() == 0.0);
        return std::pair{up.slope(0.03, 0.27), down.slope(0.03, 0.27)};
    };
    const auto [up_default, down_default] = ramps(false);
    const auto [up_set, down_set] = ramps(true);
    CHECK(up_default == doctest::Approx(0.3).epsilon(0.05));  // the robot's own 300 / 600 mm/s^2
    CHECK(down_default == doctest::Approx(0.6).epsilon(0.05));
    CHECK(up_set == doctest::Approx(0.1).epsilon(0.05));
    CHECK(down_set == doctest::Approx(0.2).epsilon(0.05));
}

TEST_CASE("sim: SETRV caps rotation; SETRA changes how fast it ramps") {
    sim_rig r{{.enable_motors = true}};
    REQUIRE(r.connect());
    body::body_controller b{r.conn};
    pioneer_memory m;
    auto& pioneer = b.pioneer(0);
    const std::size_t mark = r.log.all.size();
    double wmax = 0;
    ramp_probe up;
    run(r, b, m, 4.0, [&](int) {
        pioneer.set_max_rot_velocity(20 * deg);
        pioneer.act(SETRA, 30 * deg);
        pioneer.act(TURNLEFT, 1.0);  // 57 deg/s asked, under the robot's 100 deg/s
        wmax = std::max(wmax, r.bot.rot_velocity());
        up.sample(r.bot.time(), r.bot.rot_velocity());
    });
    CHECK(wmax <= 20 * deg + 1e-9);
    CHECK(r.bot.rot_velocity() == doctest::Approx(20 * deg));
    CHECK(*m.value<"robot.rotvel">() == doctest::Approx(20 * deg).epsilon(0.03));
    CHECK(up.slope(0.03, 0.3) == doctest::Approx(30 * deg).epsilon(0.05));
    CHECK(r.log.count(arcos::command::setrv, mark) == 1);
    CHECK(r.log.count(arcos::command::setra, mark) == 1);
    // SETRV also caps DHEAD's turn.
    wmax = 0;
    REQUIRE(pioneer.act(DHEAD, pi / 4));
    run(r, b, m, 6.0, [&](int) { wmax = std::max(wmax, std::fabs(r.bot.rot_velocity())); });
    CHECK(wmax <= 20 * deg + 1e-9);
    CHECK(r.bot.rot_velocity() == 0.0);
}

TEST_CASE("sim: each gripper command moves the paddles and the lift, and the SIP's gripper keys follow") {
    sim_rig r{{.enable_motors = true}};
    REQUIRE(r.connect());
    body::body_controller b{r.conn};
    pioneer_memory m;
    auto& pioneer = b.pioneer(0);
    const auto& g = r.bot.gripper_state();
    struct keys {
        bool open, closed, up, down, moving;
    };
    const auto in_memory = [&] {
        return keys{*m.value<"gripper.open">(), *m.value<"gripper.closed">(), *m.value<"gripper.up">(),
                    *m.value<"gripper.down">(), *m.value<"gripper.moving">()};
    };
    const auto expect = [&](keys k) {
        const keys got = in_memory();
        CHECK(got.open == k.open);
        CHECK(got.closed == k.closed);
        CHECK(got.up == k.up);
        CHECK(got.down == k.down);
        CHECK(got.moving == k.moving);
    };
    run(r, b, m, 0.3);
    expect({.open = true, .closed = false, .up = false, .down = true, .moving = false});  // open and down at power-on

    SUBCASE("CLOSE, OPEN") {
        pioneer.act(CLOSE);
        run(r, b, m, 0.4);
        CHECK(g.paddle_motion == 1);
        expect({false, false, false, true, true});
        run(r, b, m, 1.0);
        CHECK(g.paddles_closed());
        expect({false, true, false, true, false});
        pioneer.act(OPEN);
        run(r, b, m, 1.2);
        CHECK(g.paddles_open());
        expect({true, false, false, true, false});
    }
    SUBCASE("GRIPPER_STOP stops the paddles where they are") {
        pioneer.act(CLOSE);
        run(r, b, m, 0.5);
        pioneer.act(GRIPPER_STOP);
        run(r, b, m, 0.3);
        const double at = g.paddles;
        CHECK(at > 0.2);
        CHECK(at < 0.9);
        run(r, b, m, 1.0);
        CHECK(g.paddles == at);
        expect({false, false, false, true, false});
    }
    SUBCASE("LIFT_UP, LIFT_DOWN") {
        pioneer.act(LIFT_UP);
        run(r, b, m, 0.5);
        CHECK(g.lift_motion == 1);
        expect({true, false, false, false, true});
        run(r, b, m, 2.0);
        CHECK(g.lift_up());
        expect({true, false, true, false, false});
        pioneer.act(LIFT_DOWN);
        run(r, b, m, 2.3);
        CHECK(g.lift_down());
        expect({true, false, false, true, false});
    }
    SUBCASE("LIFT_STOP stops the lift where it is") {
        pioneer.act(LIFT_UP);
        run(r, b, m, 0.6);
        pioneer.act(LIFT_STOP);
        run(r, b, m, 0.3);
        const double at = g.lift;
        CHECK(at > 0.1);
        CHECK(at < 0.6);
        run(r, b, m, 1.0);
        CHECK(g.lift == at);
        expect({true, false, false, false, false});  // neither up nor down, still
    }
    SUBCASE("STORE closes and raises; DEPLOY opens and lowers") {
        pioneer.act(STORE);
        run(r, b, m, 2.4);
        CHECK(g.paddles_closed());
        CHECK(g.lift_up());
        expect({false, true, true, false, false});
        pioneer.act(DEPLOY);
        run(r, b, m, 2.4);
        CHECK(g.paddles_open());
        CHECK(g.lift_down());
        expect({true, false, false, true, false});
    }
    SUBCASE("HALT stops both") {
        pioneer.act(STORE);
        run(r, b, m, 0.5);
        pioneer.act(HALT);
        run(r, b, m, 0.3);
        const double paddles = g.paddles, lift = g.lift;
        CHECK(paddles > 0.2);
        CHECK(paddles < 0.95);
        CHECK(lift > 0.1);
        CHECK(lift < 0.5);
        run(r, b, m, 1.0);
        CHECK(g.paddles == paddles);
        CHECK(g.lift == lift);
        expect({false, false, false, false, false});
    }
    SUBCASE("LIFT_CARRY runs the lift that long, once") {
        const std::size_t mark = r.log.all.size();
        REQUIRE(pioneer.act(LIFT_CARRY, 0.5));  // of the 2 s from bottom to top
        run(r, b, m, 1.0);
        CHECK(g.lift == doctest::Approx(0.25).epsilon(0.05));
        CHECK_FALSE(g.lift_moving());
        run(r, b, m, 2.0);  // the keep-alive does not run it again
        CHECK(g.lift == doctest::Approx(0.25).epsilon(0.05));
        expect({true, false, false, false, false});
        REQUIRE(pioneer.lift_carry(-0.2));
        run(r, b, m, 1.0);
        CHECK(g.lift == doctest::Approx(0.15).epsilon(0.05));
        const auto vals = r.log.of(arcos::command::gripperval, mark);
        REQUIRE(vals.size() == 2);
        CHECK(vals[0].value == 25);
        CHECK(vals[1].value == -10);
        CHECK(r.log.count(arcos::command::gripper, mark) == 2);
    }
    SUBCASE("GRIP_PRESSURE sets the squeeze time, sent once however often asked") {
        const std::size_t mark = r.log.all.size();
        CHECK(r.bot.grasp_time() == 10);  // the simulator's default, 200 ms
        run(r, b, m, 1.0, [&](int) { pioneer.act(GRIP_PRESSURE, 0.3); });
        CHECK(r.bot.grasp_time() == 15);
        CHECK(r.log.count(arcos::command::gripper, mark) == 1);
        CHECK(r.log.count(arcos::command::gripperval, mark) == 1);
        // The paddles are untouched.
        expect({true, false, false, true, false});
    }
}

TEST_CASE("sim: the break beams see the cup between the paddles; CLOSE takes it") {
    sim_rig r{{.enable_motors = true}};
    REQUIRE(r.world.add_object("cup", {0.30, 0.0}));  // at the inner beam
    r.bot.reset();
    REQUIRE(r.connect());
    body::body_controller b{r.conn};
    pioneer_memory m;
    auto& pioneer = b.pioneer(0);
    run(r, b, m, 0.3);
    CHECK(*m.value<"gripper.beam">() == true);
    CHECK(*m.value<"gripper.outer_beam">() == false);
    // Back off 8 cm: the cup is at the outer beam.
    REQUIRE(pioneer.act(MOVE, -0.08));
    run(r, b, m, 3.0);
    CHECK(*m.value<"gripper.beam">() == false);
    CHECK(*m.value<"gripper.outer_beam">() == true);
    REQUIRE(pioneer.move_by(0.06));
    pioneer.act(CLOSE);
    run(r, b, m, 3.0);
    CHECK(*m.value<"gripper.closed">() == true);
    CHECK(r.bot.held_object() == 0);
    CHECK(*m.value<"gripper.beam">() == true);  // held at 0.31 m, on the inner beam
}

TEST_CASE("sim: a refused request sends nothing and says why") {
    sim_rig r{{.enable_motors = true}};
    REQUIRE(r.connect());
    body::body_controller b{r.conn};
    pioneer_memory m;
    auto& pioneer = b.pioneer(0);
    const std::size_t mark = r.log.all.size();
    CHECK_FALSE(pioneer.act(DHEAD, 3 * pi / 2));
    CHECK(pioneer.last_refusal().text().view().starts_with("DHEAD: beyond +-180 degrees"));
    CHECK_FALSE(pioneer.act(MOVE));
    CHECK(pioneer.last_refusal().text().view() == "MOVE: no distance given (m)");
    run(r, b, m, 2.0);
    CHECK(r.log.count(arcos::command::dhead, mark) == 0);
    CHECK(r.log.count(arcos::command::move, mark) == 0);
    CHECK(r.bot.true_pose().th == 0.0);
}
