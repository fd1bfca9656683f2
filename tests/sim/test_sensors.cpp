// The world acting on the robot: walls stop it and set the stall and
// bumper bits, sonar rays measure the walls, the gripper takes an object
// only when it is between the paddles.
#include <cmath>
#include <numbers>

#include <doctest/doctest.h>

#include "borg/body/arcos/commands.hpp"
#include "borg/body/arcos/sip.hpp"
#include "borg/body/arcos/sip_encoder.hpp"
#include "borg/sim/robot.hpp"
#include "borg/sim/world.hpp"
#include "sim_test_util.hpp"

namespace sim = borg::sim;
namespace arcos = borg::body::arcos;
using sim::deg_to_rad;
using sim_test::wall_at;

TEST_CASE("walls: driving into a wall stops the robot and sets the stall bits") {
    const sim::world w = wall_at(2.0);
    sim::robot r{w};
    r.enable_motors(true);
    REQUIRE(r.set_velocity(0.5));
    r.advance(3);
    CHECK_FALSE(r.stalled());
    r.advance(3);
    // The body (radius 250 mm) touches the wall.
    MESSAGE("stopped by the wall at x = ", r.true_pose().x, " m");
    CHECK(r.true_pose().x == doctest::Approx(1.75).epsilon(1e-6));
    CHECK(r.odometry().x == doctest::Approx(1.75).epsilon(1e-6));
    CHECK(r.stalled());
    CHECK(r.velocity() == 0);
    CHECK(r.front_bumpers() == 0x04);  // the middle one of five
    CHECK(r.rear_bumpers() == 0);
    // It keeps pushing (the set point stays) and stays stalled.
    r.advance(1);
    CHECK(r.stalled());
    CHECK(r.true_pose().x == doctest::Approx(1.75).epsilon(1e-6));

    // In the SIP: both stall bits and front bumper 2.
    const auto sip = arcos::encode_sip(r.report(), arcos::p3dx_sh);
    arcos::robot_state s;
    REQUIRE(arcos::decode_sip(sip.pkt.view(), arcos::p3dx_sh, s) == arcos::sip_status::ok);
    CHECK(s.left_stall);
    CHECK(s.right_stall);
    CHECK(s.front_bumpers == 0x04);
    CHECK(s.stall_bumpers == 0x0901);

    // Backing off clears the stall, then the bumper.
    REQUIRE(r.set_velocity(-0.2));
    r.advance(0.05);
    CHECK_FALSE(r.stalled());
    r.advance(1);
    CHECK(r.front_bumpers() == 0);
    CHECK(r.true_pose().x < 1.7);
}

TEST_CASE("walls: the bumper that faces the wall, front and rear") {
    SUBCASE("front right") {
        sim::world w = wall_at(2.0);
        w.start = {0, 0, 30 * deg_to_rad};
        sim::robot r{w};
        r.enable_motors(true);
        r.set_velocity(0.5);
        r.advance(8);
        CHECK(r.stalled());
        CHECK(r.true_pose().x == doctest::Approx(1.75).epsilon(1e-6));
        // The wall is 30 degrees to the right: bumper 3 (0 is the leftmost).
        CHECK(r.front_bumpers() == 0x08);
    }
    SUBCASE("rear") {
        const sim::world w = wall_at(-1.0);
        sim::robot r{w};
        r.enable_motors(true);
        r.set_velocity(-0.3);
        r.advance(6);
        CHECK(r.stalled());
        CHECK(r.true_pose().x == doctest::Approx(-0.75).epsilon(1e-6));
        CHECK(r.rear_bumpers() == 0x04);
        CHECK(r.front_bumpers() == 0);
    }
    SUBCASE("turning on the spot at a wall is never blocked") {
        sim::world w = wall_at(2.0);
        w.start = {1.76, 0, 0};
        sim::robot r{w};
        r.enable_motors(true);
        r.set_rot_velocity(90 * deg_to_rad);
        r.advance(2);
        CHECK(r.rot_velocity() > 0);
        CHECK_FALSE(r.stalled());
    }
    SUBCASE("a robot placed too close can drive away, not closer") {
        sim::world w = wall_at(2.0);
        w.start = {1.85, 0, 0};
        sim::robot r{w};
        r.enable_motors(true);
        r.set_velocity(0.2);
        r.advance(1);
        CHECK(r.true_pose().x == doctest::Approx(1.85));
        CHECK(r.stalled());
        r.set_velocity(-0.2);
        r.advance(1);
        CHECK(r.true_pose().x < 1.85);
        CHECK_FALSE(r.stalled());
    }
}

TEST_CASE("sonar: ranges are the distances to the walls along each disc's axis") {
    const sim::world w = wall_at(2.0);
    sim::robot r{w};
    r.update_sonar();
    REQUIRE(r.sonar_count() == 16);
    // Disc 3 sits at (166, 27) mm and looks 10 degrees left; disc 4 mirrors it.
    const double d3 = (2.0 - 0.166) / std::cos(10 * deg_to_rad);
    MESSAGE("sonar 3 with a wall 2 m ahead: ", r.sonar_range(3), " m (expected ", d3, ")");
    CHECK(r.sonar_range(3) == doctest::Approx(d3).epsilon(1e-9));
    CHECK(r.sonar_range(4) == doctest::Approx(d3).epsilon(1e-9));
    CHECK(r.sonar_range(2) == doctest::Approx((2.0 - 0.148) / std::cos(30 * deg_to_rad)).epsilon(1e-9));
    CHECK(r.sonar_range(1) == doctest::Approx((2.0 - 0.114) / std::cos(50 * deg_to_rad)).epsilon(1e-9));
    // Disc 0 looks along the wall, the rear ones away from it: nothing within 5 m.
    CHECK(r.sonar_range(0) == 5.0);
    for (std::size_t i = 8; i != 16; ++i) CHECK(r.sonar_range(i) == 5.0);

    // Turned round, the rear discs 11 and 12 see it.
    r.set_true_pose({0, 0, std::numbers::pi});
    r.update_sonar();
    const sim::world behind = wall_at(-2.0);
    sim::robot back{behind};
    back.update_sonar();
    const double d11 = (2.0 - 0.255) / std::cos(10 * deg_to_rad);
    CHECK(back.sonar_range(11) == doctest::Approx(d11).epsilon(1e-9));
    CHECK(back.sonar_range(12) == doctest::Approx(d11).epsilon(1e-9));
    CHECK(back.sonar_range(3) == 5.0);

    // Farther than 5 m reads 5 m.
    const sim::world far = wall_at(7.0);
    sim::robot f{far};
    f.update_sonar();
    CHECK(f.sonar_range(3) == 5.0);

    // The nearest of several walls.
    sim::world two = wall_at(3.0);
    two.add_wall({{1.0, -0.5}, {1.0, 0.5}});
    sim::robot t{two};
    t.update_sonar();
    CHECK(t.sonar_range(3) == doctest::Approx((1.0 - 0.166) / std::cos(10 * deg_to_rad)));
    CHECK(t.sonar_range(1) == doctest::Approx((3.0 - 0.114) / std::cos(50 * deg_to_rad)));
}

TEST_CASE("sonar: noise is seeded and small") {
    const sim::world w = wall_at(2.0);
    sim::robot_options o;
    o.noise.enabled = true;
    o.noise.seed = 3;
    sim::robot a{w, o}, b{w, o};
    a.update_sonar();
    b.update_sonar();
    const double d3 = (2.0 - 0.166) / std::cos(10 * deg_to_rad);
    CHECK(a.sonar_range(3) == b.sonar_range(3));
    CHECK(a.sonar_range(3) != d3);
    CHECK(std::fabs(a.sonar_range(3) - d3) < 0.06);
}

TEST_CASE("gripper: it takes the cup only when the cup is between the paddles") {
    sim::world w;
    w.add_object("cup", {0.6, 0.0});
    sim::robot r{w};
    r.enable_motors(true);
    using gc = arcos::gripper_command;

    // Power-on: paddles open, lift down, nothing in the beams.
    CHECK(r.grip_state_bits() == 0x21);
    CHECK(r.digin_bits() == 0x30);

    // The cup is 0.6 m ahead: beyond the paddles. Closing takes nothing.
    r.gripper(gc::close);
    r.advance(0.5);
    CHECK(r.gripper_state().paddles_moving());
    CHECK(r.grip_state_bits() == 0x24);
    r.advance(0.6);
    CHECK(r.gripper_state().paddles_closed());
    CHECK(r.grip_state_bits() == 0x22);
    CHECK(r.held_object() == -1);
    CHECK(r.digin_bits() == 0x01);  // paddle contacts pressed (active low), not open
    r.gripper(gc::open);
    r.advance(1.1);
    CHECK(r.gripper_state().paddles_open());

    // Beside the paddles (0.15 m to the left): not between them either.
    r.set_true_pose({0.3, -0.15, 0});
    CHECK_FALSE(r.between_paddles(r.object_position(0)));
    r.gripper(gc::close);
    r.advance(1.1);
    CHECK(r.held_object() == -1);
    r.gripper(gc::open);
    r.advance(1.1);

    // Drive up to it: 0.3 m ahead of the centre it is between the paddles
    // and breaks the inner beam.
    r.set_true_pose({0.3, 0, 0});
    CHECK(r.between_paddles(r.object_position(0)));
    CHECK(r.digin_bits() == 0x38);
    r.gripper(gc::close);
    r.advance(0.9);
    CHECK(r.held_object() == -1);  // still closing
    r.advance(0.2);
    REQUIRE(r.held_object() == 0);
    CHECK(r.grip_state_bits() == 0x22);

    // It rides along.
    r.set_velocity(0.2);
    r.advance(3);
    r.set_velocity(0);
    r.advance(1);
    const auto grip = r.gripper_point();
    CHECK(r.object_position(0).x == doctest::Approx(grip.x));
    CHECK(r.object_position(0).x == doctest::Approx(r.true_pose().x + 0.31));
    CHECK(r.object_position(0).x > 1.0);

    // The lift raises it.
    r.gripper(gc::lift_up);
    r.advance(1.0);
    CHECK(r.grip_state_bits() == 0x42);
    r.advance(1.1);
    CHECK(r.grip_state_bits() == 0x12);

    // Opening drops it where it is; backing off leaves it there.
    const auto dropped = r.object_position(0);
    r.gripper(gc::open);
    CHECK(r.held_object() == -1);
    r.advance(1.1);
    r.set_velocity(-0.2);
    r.advance(2);
    CHECK(r.object_position(0) == dropped);
}

TEST_CASE("gripper: store, deploy, lift carry") {
    sim::world w;
    sim::robot r{w};
    using gc = arcos::gripper_command;
    r.gripper(gc::store);
    r.advance(2.1);
    CHECK(r.grip_state_bits() == 0x12);  // closed and up
    r.gripper(gc::deploy);
    r.advance(2.1);
    CHECK(r.grip_state_bits() == 0x21);  // open and down
    // Lift carry: GRIPPER 17, then GRIPPERVAL 25 (0.5 s up): a quarter of the way.
    r.gripper(gc::lift_carry);
    r.gripper_value(25);
    r.advance(1.0);
    CHECK(r.gripper_state().lift == doctest::Approx(0.25));
    CHECK(r.grip_state_bits() == 0x31);  // lift stopped between
    CHECK((r.digin_bits() & 0x02) != 0);  // not at an end
    // Grip pressure: GRIPPER 16, GRIPPERVAL 30.
    r.gripper(gc::pressure);
    r.gripper_value(30);
    CHECK(r.grasp_time() == 30);
}
