// Command merging: the requests of a cycle merged per channel, the latest
// winning, sent once per cycle; the keep-alive when nothing changes; and
// the same through body_controller against the simulated Pioneer.
#include <cmath>
#include <cstdint>
#include <numbers>
#include <vector>

#include <doctest/doctest.h>

#include "borg/body/body_controller.hpp"
#include "borg/body/pioneer_commands.hpp"
#include "client_test_util.hpp"

using namespace client_test;
using namespace borg::body::actions;

namespace {

struct sent {
    std::uint8_t number;
    bool has_int;
    std::int16_t value;
    friend bool operator==(const sent&, const sent&) = default;
};

sent of(arcos::command c) { return {static_cast<std::uint8_t>(c), false, 0}; }
sent of(arcos::command c, std::int16_t v) { return {static_cast<std::uint8_t>(c), true, v}; }

/// emit() into a list of (command, argument).
std::vector<sent> emit(body::command_merger& m, double now) {
    std::vector<sent> out;
    m.emit(now, arcos::p3dx_sh, [&](const arcos::packet& p) {
        const auto c = arcos::parse_command(p.view());
        out.push_back({c.number, c.has_int, c.value});
    });
    return out;
}

}  // namespace

namespace doctest {
template <>
struct StringMaker<sent> {
    static String convert(const sent& s) {
        return String("{") + toString(static_cast<int>(s.number)) + (s.has_int ? String(" ") + toString(s.value) : "") +
               "}";
    }
};
}  // namespace doctest

TEST_CASE("merging: the latest request per channel goes out, once per cycle") {
    body::command_merger m;
    // Two behaviors in one tick.
    m.act(MOVEFORWARD, 0.3);
    m.act(TURNLEFT, 0.2);
    m.act(MOVEFORWARD, 0.1);   // the second behavior: this translation wins
    m.act(TURNRIGHT, 0.35);    // and this rotation
    CHECK(emit(m, 10.0) == std::vector<sent>{of(arcos::command::vel, 100), of(arcos::command::rvel, -20)});
    // Not due again within the cycle, whatever is asked.
    m.act(MOVEFORWARD, 0.5);
    CHECK_FALSE(m.due(10.05));
    CHECK(emit(m, 10.05).empty());
    // Next cycle: only the channel that changed.
    CHECK(emit(m, 10.1) == std::vector<sent>{of(arcos::command::vel, 500)});
    // The same request again: nothing new to say.
    m.act(MOVEFORWARD, 0.5);
    CHECK(emit(m, 10.2).empty());
    CHECK(emit(m, 10.3).empty());
    CHECK(emit(m, 10.4).empty());
    CHECK(emit(m, 10.5).empty());
    // 0.5 s after the last motion command: the set points again (the keep-alive).
    CHECK(emit(m, 10.6) == std::vector<sent>{of(arcos::command::vel, 500), of(arcos::command::rvel, -20)});
    CHECK(emit(m, 10.7).empty());
}

TEST_CASE("merging: PULSE when there is no set point") {
    body::command_merger m;
    CHECK(emit(m, 0.0) == std::vector<sent>{of(arcos::command::pulse)});
    for (int i = 1; i != 5; ++i) CHECK(emit(m, i * 0.1).empty());
    CHECK(emit(m, 0.5) == std::vector<sent>{of(arcos::command::pulse)});
    CHECK(emit(m, 1.0) == std::vector<sent>{of(arcos::command::pulse)});
}

TEST_CASE("merging: STOP, heading, wheels, gripper, motors") {
    body::command_merger m;
    SUBCASE("stop after motion") {
        m.act(MOVEFORWARD, 0.3);
        (void)emit(m, 0.0);
        m.act(STOP);
        CHECK(emit(m, 0.1) ==
              std::vector<sent>{of(arcos::command::stop), of(arcos::command::vel, 0)});  // RVEL was 0 already
    }
    SUBCASE("a motion request after STOP in the same cycle cancels it") {
        m.stop();
        m.act(MOVEBACKWARD, 0.2);
        CHECK(emit(m, 0.0) == std::vector<sent>{of(arcos::command::vel, -200), of(arcos::command::rvel, 0)});
    }
    SUBCASE("heading replaces the rotation rate") {
        m.set_velocity(0.2, 0.1);
        (void)emit(m, 0.0);
        m.act(HEADING, std::numbers::pi / 2);
        CHECK(emit(m, 0.1) == std::vector<sent>{of(arcos::command::head, 90)});
        m.set_heading(-std::numbers::pi / 2);
        CHECK(emit(m, 0.2) == std::vector<sent>{of(arcos::command::head, 270)});
    }
    SUBCASE("wheels, then back to velocity") {
        m.set_wheels(0.2, 0.4);
        CHECK(emit(m, 0.0) ==
              std::vector<sent>{of(arcos::command::vel2, static_cast<std::int16_t>((10 << 8) | 20))});
        m.act(TURNLEFT, 0.5);
        CHECK(emit(m, 0.1) == std::vector<sent>{of(arcos::command::vel, 0), of(arcos::command::rvel, 29)});
    }
    SUBCASE("gripper: the latest per channel, paddles and lift apart") {
        m.act(OPEN);
        m.act(LIFT_UP);
        m.act(CLOSE);  // the paddles' latest
        CHECK(emit(m, 0.0) == std::vector<sent>{of(arcos::command::gripper, 2), of(arcos::command::gripper, 4)});
        m.act(CLOSE);  // again, at once: already said
        CHECK(emit(m, 0.1).empty());
        m.act(CLOSE);  // again, after the keep-alive time: said again
        CHECK(emit(m, 0.6) == std::vector<sent>{of(arcos::command::gripper, 2)});
        m.act(STORE);
        CHECK(emit(m, 0.7) == std::vector<sent>{of(arcos::command::gripper, 4)});  // closed already said at 0.6
        m.act(DEPLOY);
        CHECK(emit(m, 0.8) == std::vector<sent>{of(arcos::command::gripper, 1), of(arcos::command::gripper, 5)});
    }
    SUBCASE("motors") {
        m.act(MOTORS_ON);
        CHECK(emit(m, 0.0) == std::vector<sent>{of(arcos::command::enable, 1)});
        m.enable_motors(false);
        CHECK(emit(m, 0.1) == std::vector<sent>{of(arcos::command::enable, 0)});
    }
    SUBCASE("e-stop goes out at once") {
        m.act(MOVEFORWARD, 0.3);
        (void)emit(m, 0.0);
        m.e_stop();
        CHECK(m.due(0.01));
        CHECK(emit(m, 0.01) == std::vector<sent>{of(arcos::command::e_stop)});
        CHECK(emit(m, 0.1) == std::vector<sent>{});  // VEL 0 / RVEL 0 count as sent
    }
    SUBCASE("a value that is not a number is refused") {
        CHECK_FALSE(m.act(MOVEFORWARD, INFINITY));
        CHECK_FALSE(m.act(HEADING));
        CHECK(m.act(MOVEFORWARD));  // the default speed
        CHECK(m.translation() == doctest::Approx(0.3));
    }
}

namespace {

/// Runs the rig and the body for dt, a tick every 10 ms; each() is what the
/// behaviors ask in that tick.
template <class Body, class Each>
void run(sim_rig& r, Body& b, double dt, Each&& each) {
    const int n = static_cast<int>(dt / 0.01 + 0.5);
    for (int i = 0; i != n; ++i) {
        each(i);
        b.update();
        r.step(0.01);
    }
}

}  // namespace

TEST_CASE("body: two behaviors command in every tick: one VEL per cycle, with the latest value") {
    sim_rig r{{.enable_motors = true}};
    REQUIRE(r.connect());
    body::body_controller b{r.conn};
    auto& pioneer = b.pioneer(0);
    const std::size_t mark = r.log.all.size();
    run(r, b, 1.0, [&](int i) {
        pioneer.act(MOVEFORWARD, 0.5);                     // behavior A
        pioneer.act(MOVEFORWARD, 0.1 + 0.01 * (i / 10));   // behavior B, later in the tick: it wins
    });
    const auto vels = r.log.of(arcos::command::vel, mark);
    REQUIRE(vels.size() >= 9);
    CHECK(vels.size() <= 11);
    for (std::size_t k = 0; k != vels.size(); ++k) {
        CAPTURE(k);
        CHECK(vels[k].value != 500);  // A never got through
        CHECK(vels[k].value >= 100);
        CHECK(vels[k].value <= 200);
        if (k > 0) {
            CHECK(vels[k].value > vels[k - 1].value);            // each cycle said something new
            CHECK(vels[k].at - vels[k - 1].at >= 0.099);        // and never twice in a cycle
        }
    }
    // The rotation was never asked: RVEL 0 once (entering velocity mode), then the keep-alives.
    const auto rvels = r.log.of(arcos::command::rvel, mark);
    REQUIRE(rvels.size() >= 1);
    CHECK(rvels.size() <= 3);
    CHECK(rvels[0].value == 0);
    CHECK(r.log.count(arcos::command::pulse, mark) == 0);  // there was always something to say
    CHECK(r.bot.velocity() > 0.1);
}

TEST_CASE("body: idle: PULSE every 0.5 s; set points re-sent every 0.5 s; the robot's watchdog is kept") {
    sim_rig r{{.enable_motors = true}};
    REQUIRE(r.connect());
    body::body_controller b{r.conn};
    auto& pioneer = b.pioneer(0);

    std::size_t mark = r.log.all.size();
    run(r, b, 3.0, [](int) {});
    const auto pulses = r.log.count(arcos::command::pulse, mark);
    CHECK(pulses >= 5);
    CHECK(pulses <= 7);
    CHECK(r.log.count(arcos::command::vel, mark) == 0);
    CHECK_FALSE(r.server.watchdog_expired());

    mark = r.log.all.size();
    run(r, b, 3.0, [&](int i) {
        if (i == 0) pioneer.act(MOVEFORWARD, 0.2);  // asked once, then nothing
    });
    const auto vels = r.log.of(arcos::command::vel, mark);
    CHECK(vels.size() >= 6);  // the first, then every 0.5 s
    CHECK(vels.size() <= 8);
    for (const auto& v : vels) CHECK(v.value == 200);
    for (std::size_t k = 1; k < vels.size(); ++k) CHECK(vels[k].at - vels[k - 1].at == doctest::Approx(0.5).epsilon(0.05));
    CHECK(r.log.count(arcos::command::pulse, mark) == 0);
    CHECK_FALSE(r.server.watchdog_expired());
    CHECK(r.bot.velocity() == doctest::Approx(0.2));
}

TEST_CASE("body: the SIPs stop: the set points become 0; pioneer(i) out of range does nothing") {
    sim_rig r{{.enable_motors = true}};
    REQUIRE(r.connect());
    body::body_controller b{r.conn};
    auto& pioneer = b.pioneer(0);
    run(r, b, 1.0, [&](int) { pioneer.act(MOVEFORWARD, 0.3); });
    r.gate.mute = true;
    run(r, b, 2.5, [](int) {});
    CHECK(pioneer.status() == body::link_status::sip_lost);
    CHECK(pioneer.commands().translation() == 0.0);
    CHECK(r.bot.velocity() == doctest::Approx(0.0));

    auto& none = b.pioneer(3);
    CHECK_FALSE(none.exists());
    CHECK(none.act(MOVEFORWARD, 1.0));
    CHECK(none.update() == 0);
    CHECK(none.status() == body::link_status::idle);
}

TEST_CASE("body: E_STOP goes out at once, not with the next cycle") {
    sim_rig r{{.enable_motors = true}};
    REQUIRE(r.connect());
    body::body_controller b{r.conn};
    auto& pioneer = b.pioneer(0);
    run(r, b, 0.5, [&](int) { pioneer.act(MOVEFORWARD, 0.3); });
    const std::size_t mark = r.log.all.size();
    pioneer.act(E_STOP);
    r.link.pump();
    CHECK(r.log.count(arcos::command::e_stop, mark) == 1);
}
