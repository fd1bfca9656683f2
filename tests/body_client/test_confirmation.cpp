// Requests sent once whose packet the robot never read (a noisy line) are
// asked again until the SIPs show their effect (command_confirmation.hpp):
// ENABLE, and the gripper's paddles and lift. Against the simulated Pioneer
// in-process, on simulated time; the client's bytes are lost while `deaf`.
#include <doctest/doctest.h>

#include "borg/body/body_controller.hpp"
#include "borg/body/command_confirmation.hpp"
#include "client_test_util.hpp"

using namespace client_test;
using namespace borg::body::actions;

namespace {

template <class Body>
void run(sim_rig& r, Body& b, double dt) {
    for (int i = 0; i != static_cast<int>(dt / 0.01 + 0.5); ++i) {
        r.step(0.01);
        b.update();
    }
}

}  // namespace

TEST_CASE("confirmation: a lost ENABLE is sent again until the SIPs show the motors on") {
    sim_rig r{{.enable_motors = true}};
    REQUIRE(r.connect());
    body::body_controller b{r.conn};
    run(r, b, 0.5);
    REQUIRE(r.bot.motors_enabled());

    b.pioneer(0).act(MOTORS_OFF);
    run(r, b, 0.5);
    REQUIRE_FALSE(r.bot.motors_enabled());

    r.gate.deaf = true;  // MOTORS_ON is lost on the way
    b.pioneer(0).act(MOTORS_ON);
    run(r, b, 0.3);
    CHECK_FALSE(r.bot.motors_enabled());
    r.gate.deaf = false;
    const std::size_t mark = r.log.all.size();
    run(r, b, 1.5);
    CHECK(r.bot.motors_enabled());
    CHECK(r.log.count(arcos::command::enable, mark) == 1);  // asked again once, not in every cycle
    CHECK(b.pioneer(0).confirmations().retries() == 1);
    CHECK_FALSE(b.pioneer(0).confirmations().pending());
    run(r, b, 2.0);
    CHECK(r.log.count(arcos::command::enable, mark) == 1);  // confirmed: nothing more
}

TEST_CASE("confirmation: motors the robot switched off itself are not switched on again") {
    sim_rig r{{.enable_motors = true}};
    REQUIRE(r.connect());
    body::body_controller b{r.conn};
    run(r, b, 0.5);  // the SIPs showed the motors on: the handshake's ENABLE is confirmed
    REQUIRE(r.bot.motors_enabled());
    const std::size_t mark = r.log.all.size();
    r.bot.enable_motors(false);  // e.g. the robot's own fault handling
    run(r, b, 3.0);
    CHECK_FALSE(r.bot.motors_enabled());
    CHECK(r.log.count(arcos::command::enable, mark) == 0);
    CHECK(b.pioneer(0).confirmations().retries() == 0);
}

TEST_CASE("confirmation: a lost CLOSE is sent again until the paddles close") {
    sim_rig r{{.enable_motors = true}};
    REQUIRE(r.connect());
    body::body_controller b{r.conn};
    b.pioneer(0).act(OPEN);
    run(r, b, 3.0);
    REQUIRE(r.conn.state().sip.paddles == arcos::paddle_state::open);

    r.gate.deaf = true;
    b.pioneer(0).act(CLOSE);  // once, as a behavior's on_start asks
    run(r, b, 0.3);
    r.gate.deaf = false;
    run(r, b, 0.2);
    CHECK(r.conn.state().sip.paddles == arcos::paddle_state::open);  // the robot never heard it
    run(r, b, 4.0);
    CHECK(r.conn.state().sip.paddles == arcos::paddle_state::closed);
    CHECK(b.pioneer(0).confirmations().retries() == 1);
}

TEST_CASE("confirmation: the lift, and a request the robot keeps ignoring is given up after max_retries") {
    SUBCASE("a lost LIFT_UP") {
        sim_rig r{{.enable_motors = true}};
        REQUIRE(r.connect());
        body::body_controller b{r.conn};
        b.pioneer(0).act(LIFT_DOWN);
        run(r, b, 4.0);
        REQUIRE(r.conn.state().sip.lift == arcos::lift_state::down);
        r.gate.deaf = true;
        b.pioneer(0).act(LIFT_UP);
        run(r, b, 0.3);
        r.gate.deaf = false;
        run(r, b, 5.0);
        CHECK(r.conn.state().sip.lift == arcos::lift_state::up);
    }
    SUBCASE("the robot never hears: 5 retries, then it stops asking") {
        sim_rig r{{.enable_motors = true}};
        REQUIRE(r.connect());
        body::body_controller b{r.conn};
        run(r, b, 0.5);
        r.gate.deaf = true;
        b.pioneer(0).act(CLOSE);
        run(r, b, 10.0);
        CHECK(b.pioneer(0).confirmations().retries() == 5);
        CHECK_FALSE(b.pioneer(0).confirmations().pending());
    }
}

TEST_CASE("confirmation: the merger-level rules, without a robot") {
    body::command_confirmation c;
    body::command_merger m;
    arcos::robot_state sip{};
    sip.motors_enabled = false;
    sip.estop = true;
    c.motors(true, 0.0);
    c.check(sip, 1.0, m);
    CHECK(c.retries() == 0);  // e-stop pressed: motors are not enabled behind the operator's back
    CHECK(c.pending());
    sip.estop = false;
    c.check(sip, 1.1, m);
    CHECK(c.retries() == 1);
    sip.motors_enabled = true;
    c.check(sip, 1.2, m);
    CHECK_FALSE(c.pending());
    c.gripper(body::gripper_request::close, 2.0);
    c.check(sip, 3.0, m);  // this SIP carries no GRIP_STATE: nothing to confirm with
    CHECK_FALSE(c.pending());
    CHECK(c.retries() == 1);
}
