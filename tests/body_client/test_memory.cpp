// The robot state in memory keys: every key of config/pioneer.config from
// the simulated Pioneer's SIPs, and a schema that declares only some keys.
#include <cmath>
#include <cstddef>
#include <numbers>
#include <string_view>

#include <doctest/doctest.h>

#include "behaviors.hpp"
#include "borg/body/arcos/robot_params.hpp"
#include "borg/body/robot_memory.hpp"
#include "borg/memory.hpp"
#include "borg/type_list.hpp"
#include "client_test_util.hpp"

using namespace client_test;

namespace {

void run(sim_rig& r, double dt) {
    const int n = static_cast<int>(dt / 0.01 + 0.5);
    for (int i = 0; i != n; ++i) {
        r.step(0.01);
        r.conn.update();
    }
}

}  // namespace

// A schema with two of the keys only (outside the anonymous namespace:
// the key declarations' members are read by templates only).
namespace small {
struct only_x {
    static constexpr std::string_view name = "robot.x";
    using type = double;
    static constexpr double freshness = 0.5;
    static constexpr std::size_t index = 0;
};
struct only_connected {
    static constexpr std::string_view name = "robot.connected";
    using type = bool;
    static constexpr double freshness = 0.5;
    static constexpr std::size_t index = 1;
};
struct small_schema {
    using keys = borg::type_list<only_x, only_connected>;
};

}  // namespace small

using small::only_connected;
using small::only_x;
using small::small_schema;

TEST_CASE("memory: the SIP's state in the keys of the pioneer fragment") {
    sim_rig r{{.enable_motors = true}};
    REQUIRE(r.connect());
    borg::memory<bc::memory_schema> m;

    // Before any SIP: only robot.connected.
    body::write_robot_state(m, r.conn.state(), r.t);
    CHECK(m.value<"robot.connected">() == true);
    CHECK_FALSE(m.value<"robot.x">().has_value());

    r.conn.send(arcos::cmd::vel(300));
    r.conn.send(arcos::cmd::rvel(10));
    run(r, 1.0);
    body::write_robot_state(m, r.conn.state(), r.t);
    m.set_now(r.t);

    const auto& s = r.conn.state();
    CHECK(*m.value<"robot.x">() == s.pose.x);
    CHECK(*m.value<"robot.x">() > 0.1);
    CHECK(*m.value<"robot.y">() == s.pose.y);
    CHECK(*m.value<"robot.th">() == doctest::Approx(r.bot.odometry().th).epsilon(0.05));
    CHECK(*m.value<"robot.th">() > 0.05);
    CHECK(*m.value<"robot.vel">() == doctest::Approx(0.3).epsilon(0.05));
    CHECK(*m.value<"robot.rotvel">() == doctest::Approx(10 * std::numbers::pi / 180).epsilon(0.05));
    CHECK(*m.value<"robot.battery">() == doctest::Approx(13.0).epsilon(0.01));
    CHECK(m.value<"robot.stalled">() == false);
    CHECK(m.value<"robot.bumped">() == false);
    CHECK(m.value<"robot.bumped_front">() == false);
    CHECK(m.value<"robot.bumped_rear">() == false);
    CHECK(m.value<"robot.motors">() == true);
    CHECK(m.value<"robot.estop">() == false);
    CHECK(m.value<"robot.connected">() == true);
    // The simulated gripper starts open and down, nothing between its paddles.
    CHECK(m.value<"gripper.open">() == true);
    CHECK(m.value<"gripper.closed">() == false);
    CHECK(m.value<"gripper.down">() == true);
    CHECK(m.value<"gripper.up">() == false);
    CHECK(m.value<"gripper.moving">() == false);
    CHECK(m.value<"gripper.beam">() == false);
    CHECK(m.value<"gripper.outer_beam">() == false);
    // An empty world: every sonar at its maximum range.
    CHECK(*m.value<"sonar.front">() == doctest::Approx(5.0).epsilon(0.01));
    CHECK(*m.value<"sonar.rear">() == doctest::Approx(5.0).epsilon(0.01));
    CHECK(*m.value<"sonar.left">() == doctest::Approx(5.0).epsilon(0.01));
    CHECK(*m.value<"sonar.right">() == doctest::Approx(5.0).epsilon(0.01));
    CHECK(m.holds(borg::isnow(bc::mem::robot_x > 0.1)));
    CHECK(m.refused_writes() == 0);

    // Fresh for 0.5 s.
    m.set_now(r.t + 0.6);
    CHECK_FALSE(m.holds(borg::isnow(bc::mem::robot_x > 0.1)));
}

TEST_CASE("memory: the gripper keys follow the gripper") {
    sim_rig r{{.enable_motors = true}};
    REQUIRE(r.connect());
    borg::memory<bc::memory_schema> m;
    r.conn.send(arcos::cmd::gripper(arcos::gripper_command::store));  // close and raise
    run(r, 0.3);
    body::write_robot_state(m, r.conn.state(), r.t);
    CHECK(m.value<"gripper.moving">() == true);
    run(r, 3.0);
    body::write_robot_state(m, r.conn.state(), r.t);
    CHECK(m.value<"gripper.moving">() == false);
    CHECK(m.value<"gripper.closed">() == true);
    CHECK(m.value<"gripper.open">() == false);
    CHECK(m.value<"gripper.up">() == true);
}

TEST_CASE("memory: a schema with only some of the keys gets only those") {
    sim_rig r;
    REQUIRE(r.connect());
    run(r, 0.5);
    borg::memory<small_schema> m;
    body::write_robot_state(m, r.conn.state(), r.t);
    CHECK(m.value<only_x>().has_value());
    CHECK(m.value<only_connected>() == true);
    static_assert(std::is_void_v<borg::find_key_t<small_schema, "robot.battery">>);
    CHECK_FALSE(body::write_if_declared<"robot.battery">(m, 12.0, r.t));
    CHECK(body::write_if_declared<"robot.x">(m, 2.0, r.t));
    CHECK(*m.value<only_x>() == 2.0);
}

TEST_CASE("memory: sonar groups by where each disc looks") {
    using body::sonar_group;
    const auto& s = arcos::p3dx_sh.sonar;
    CHECK(body::group_of(s[0]) == sonar_group::left);    // +90
    CHECK(body::group_of(s[1]) == sonar_group::left);    // +50
    CHECK(body::group_of(s[2]) == sonar_group::front);   // +30
    CHECK(body::group_of(s[3]) == sonar_group::front);   // +10
    CHECK(body::group_of(s[7]) == sonar_group::right);   // -90
    CHECK(body::group_of(s[9]) == sonar_group::right);   // -130
    CHECK(body::group_of(s[11]) == sonar_group::rear);   // -170
    CHECK(body::group_of(s[14]) == sonar_group::left);   // +130
    int counts[4]{};
    for (const auto& p : s) ++counts[static_cast<int>(body::group_of(p))];
    CHECK(counts[0] == 4);
    CHECK(counts[1] == 4);
    CHECK(counts[2] == 4);
    CHECK(counts[3] == 4);
}
