// The ARCOS server byte by byte on simulated time: the handshake, SIPs
// only after OPEN, motors disabled until ENABLE 1, the watchdog, CONFIG,
// CLOSE, the SIP's fields (odometry, type, flags, sonar split, gripper),
// and the commands that move the robot.
#include <algorithm>
#include <cmath>
#include <set>
#include <string>

#include <doctest/doctest.h>

#include "borg/body/arcos/commands.hpp"
#include "borg/body/arcos/config_packet.hpp"
#include "borg/body/arcos/identity.hpp"
#include "borg/body/arcos/packet.hpp"
#include "borg/body/arcos/sip.hpp"
#include "borg/sim/server.hpp"
#include "borg/sim/world.hpp"
#include "sim_test_util.hpp"

namespace sim = borg::sim;
namespace arcos = borg::body::arcos;
using sim_test::drain;
using sim_test::feed_bytewise;
using sim_test::hex;
using sim_test::of;
using sim_test::rig;
using sim_test::to_hex;

TEST_CASE("server: the handshake, byte by byte") {
    sim::world w;
    sim::robot bot{w};
    sim::server_options so;
    so.name = "AMRISim";  // to compare with the reply AMRISim was seen sending
    sim::arcos_server s{bot, so};
    CHECK(s.state() == sim::server_state::sync0);

    // A modem string first (ARIA on a serial port): skipped.
    const auto junk = hex("57 4d 53 32 0d");
    s.receive({junk.data(), junk.size()});
    CHECK(s.pending() == 0);

    feed_bytewise(s, arcos::cmd::sync0());
    CHECK(to_hex(drain(s)) == "fa fb 03 00 00 00");
    CHECK(s.state() == sim::server_state::sync1);
    feed_bytewise(s, arcos::cmd::sync1());
    CHECK(to_hex(drain(s)) == "fa fb 03 01 00 01");
    CHECK(s.state() == sim::server_state::sync2);
    feed_bytewise(s, arcos::cmd::sync2());
    // fafb1b02 "AMRISim\0Pioneer\0p3dx-sh\0" 5f52, as seen on the wire.
    CHECK(drain(s) == hex("fa fb 1b 02 41 4d 52 49 53 69 6d 00 50 69 6f 6e 65 65 72 00"
                          "70 33 64 78 2d 73 68 00 5f 52"));
    CHECK(s.state() == sim::server_state::ready);
    CHECK(s.take_events() == (sim::server_event::sync0 | sim::server_event::sync1 | sim::server_event::sync2));

    // Nothing more until OPEN, however long we wait.
    s.step(3.0);
    CHECK(s.pending() == 0);
    feed_bytewise(s, arcos::command_packet(arcos::command::open, 1));
    CHECK(s.state() == sim::server_state::open);
    CHECK(s.pending() == 0);
    s.step(0.099);
    CHECK(s.pending() == 0);
    s.step(0.001);
    const auto first = drain(s);
    REQUIRE(first.size() > 6);
    const auto p = arcos::packet_view::from_wire(first);
    REQUIRE(p);
    CHECK(p->type() == 0x32);
}

TEST_CASE("server: the SYNC2 reply names the robot") {
    rig r;
    r.send(arcos::cmd::sync0());
    r.send(arcos::cmd::sync1());
    r.send(arcos::cmd::sync2());
    REQUIRE(r.got.size() == 3);
    CHECK(of(r.got[0]) == hex("fa fb 03 00 00 00"));
    CHECK(of(r.got[1]) == hex("fa fb 03 01 00 01"));
    const auto who = arcos::parse_sync2_reply(r.got[2].view());
    REQUIRE(who);
    CHECK(who->name == "pioneer-sim");
    CHECK(who->robot_class == "Pioneer");
    CHECK(who->subclass == "p3dx-sh");
    CHECK(arcos::find_params(who->subclass) == &arcos::p3dx_sh);
}

TEST_CASE("server: an out-of-order SYNC starts the handshake again") {
    rig r;
    r.send(arcos::cmd::sync1());  // before SYNC0: no reply
    CHECK(r.got.empty());
    CHECK(r.server.state() == sim::server_state::sync0);
    r.send(arcos::cmd::sync0());
    r.send(arcos::cmd::sync2());  // SYNC1 was expected: back to the start, no reply
    CHECK(r.got.size() == 1);
    CHECK(r.server.state() == sim::server_state::sync0);
    CHECK((r.server.take_events() & sim::server_event::restart) != 0);
    r.send(arcos::cmd::sync0());
    r.send(arcos::cmd::sync1());
    r.send(arcos::cmd::sync0());  // SYNC0 again: echoed, from the start
    CHECK(r.server.state() == sim::server_state::sync1);
    r.send(arcos::cmd::sync1());
    r.send(arcos::cmd::vel(100));  // not a SYNC: ignored
    CHECK(r.server.state() == sim::server_state::sync2);
    r.send(arcos::cmd::sync2());
    CHECK(r.server.state() == sim::server_state::ready);
    std::vector<std::uint8_t> types;
    for (const auto& p : r.got) types.push_back(p.type());
    CHECK(types == std::vector<std::uint8_t>{0, 0, 1, 0, 1, 2});
    // After the handshake a 0 before OPEN is a client starting over.
    r.send(arcos::cmd::sync0());
    CHECK(r.server.state() == sim::server_state::sync1);
    CHECK(r.got.back().type() == 0);
}

TEST_CASE("server: a bad checksum is dropped") {
    rig r;
    auto bytes = of(arcos::cmd::sync0());
    bytes.back() ^= 1;
    r.link.client().write(bytes.data(), bytes.size());
    r.link.pump();
    r.collect();
    CHECK(r.got.empty());
    CHECK(r.server.decoder_stats().bad_checksum == 1);
    r.send(arcos::cmd::sync0());
    CHECK(r.got.size() == 1);
}

TEST_CASE("server: SIPs only after OPEN, one per cycle") {
    rig r;
    r.send(arcos::cmd::sync0());
    r.send(arcos::cmd::sync1());
    r.send(arcos::cmd::sync2());
    r.got.clear();
    r.run(2.0);
    CHECK(r.got.empty());
    SUBCASE("bare OPEN (p2os)") { r.send(arcos::cmd::open()); }
    SUBCASE("OPEN 1 (ARIA)") { r.send(arcos::command_packet(arcos::command::open, 1)); }
    r.run(1.0);
    CHECK(r.sip_count() == 10);
    CHECK(r.server.stats().sips == 10);
    for (const auto& p : r.got) {
        CHECK(p.type() == 0x32);  // standing still
        CHECK(p.wire()[2] <= 200);
    }
    // OPEN again changes nothing; PULSE in both forms is a no-op.
    r.send(arcos::cmd::open());
    r.send(arcos::cmd::pulse());
    r.send(arcos::command_packet(arcos::command::pulse, 1));
    r.run(1.0);
    CHECK(r.sip_count() == 20);
}

TEST_CASE("server: the motors stay disabled until ENABLE 1") {
    rig r;
    r.connect(false);
    r.send(arcos::cmd::vel(200));
    r.run(1.0);
    auto s = r.last_sip();
    CHECK_FALSE(s.motors_enabled);
    CHECK(s.xpos == 0);
    CHECK(s.type == 0x32);
    CHECK(r.bot.odometry().x == 0);

    r.send(arcos::cmd::enable(true));
    CHECK((r.server.take_events() & sim::server_event::motors_on) != 0);
    r.run(0.2);
    CHECK(r.last_sip().motors_enabled);
    CHECK(r.bot.odometry().x == 0);  // the VEL before ENABLE was not kept
    r.send(arcos::cmd::vel(200));
    r.run(1.0);
    s = r.last_sip();
    CHECK(s.type == 0x33);
    CHECK(s.motors_enabled);
    CHECK(s.vel == doctest::Approx(0.2));
    CHECK(s.xpos > 50);

    r.send(arcos::cmd::enable(false));
    r.run(0.5);
    s = r.last_sip();
    CHECK_FALSE(s.motors_enabled);
    CHECK(s.type == 0x32);
}

TEST_CASE("server: the watchdog stops the robot after 2 s without packets") {
    rig r;
    r.keepalive = false;
    r.connect();
    r.send(arcos::cmd::vel(300));
    for (int i = 0; i != 6; ++i) {
        r.run(0.5);
        r.send(arcos::cmd::pulse());
    }
    REQUIRE(r.bot.velocity() == doctest::Approx(0.3));
    // Silence.
    r.run(1.99);
    CHECK_FALSE(r.server.watchdog_expired());
    CHECK(r.bot.velocity() == doctest::Approx(0.3));
    r.run(0.02);
    CHECK(r.server.watchdog_expired());
    CHECK((r.server.take_events() & sim::server_event::watchdog_expired) != 0);
    r.run(1.0);  // braking at 600 mm/s^2 takes 0.5 s
    CHECK(r.bot.velocity() == 0);
    CHECK(r.last_sip().type == 0x32);
    CHECK(r.last_sip().motors_enabled);  // stopped, not disabled
    // A packet, any packet: the last set point resumes.
    r.send(arcos::cmd::pulse());
    CHECK_FALSE(r.server.watchdog_expired());
    CHECK((r.server.take_events() & sim::server_event::watchdog_resumed) != 0);
    r.run(1.5);
    CHECK(r.bot.velocity() == doctest::Approx(0.3));
    CHECK(r.last_sip().type == 0x33);
}

TEST_CASE("server: CONFIG is answered with a full 0x20 packet") {
    rig r;
    r.connect();
    SUBCASE("CONFIG 1 (ARIA)") { r.send(arcos::cmd::config()); }
    SUBCASE("bare CONFIG") { r.send(arcos::command_packet(arcos::command::config)); }
    const auto replies = r.of_type(arcos::config_packet_type);
    REQUIRE(replies.size() == 1);
    const auto c = arcos::parse_config(replies[0].view());
    REQUIRE(c);
    CHECK(c->robot_class == "Pioneer");
    CHECK(c->subclass == "p3dx-sh");
    CHECK(c->name == "pioneer-sim");
    CHECK(c->trans_vel_top == 2200);
    CHECK(c->rot_vel_top == 500);
    CHECK(c->trans_acc_top > 0);
    CHECK(c->rot_acc_top > 0);
    CHECK(c->trans_vel_max == 1000);
    CHECK(c->rot_vel_max == 100);
    CHECK(c->trans_accel == 300);
    CHECK(c->trans_decel == 600);
    CHECK(c->rot_accel == 100);
    CHECK(c->rot_decel == 100);
    CHECK(c->sip_cycle == 100);
    CHECK(c->watchdog == 2000);
    CHECK(c->has_gripper == 1);
    CHECK(c->front_sonar == 1);
    CHECK(c->rear_sonar == 1);
    CHECK(c->optional_fields == 21);  // every field through the charge threshold
    CHECK(replies[0].wire()[2] <= 200);

    // The current values follow SETV, SETRV, SETA, SETRA.
    r.send(arcos::cmd::setv(500));
    r.send(arcos::cmd::setrv(50));
    r.send(arcos::cmd::seta(200));
    r.send(arcos::cmd::seta(-400));
    r.send(arcos::cmd::setra(-80));
    r.send(arcos::cmd::config());
    const auto c2 = arcos::parse_config(r.of_type(arcos::config_packet_type).back().view());
    REQUIRE(c2);
    CHECK(c2->trans_vel_max == 500);
    CHECK(c2->rot_vel_max == 50);
    CHECK(c2->trans_accel == 200);
    CHECK(c2->trans_decel == 400);
    CHECK(c2->rot_accel == 100);
    CHECK(c2->rot_decel == 80);
}

TEST_CASE("server: unknown commands and 62 are ignored") {
    rig r;
    r.connect();
    r.got.clear();
    r.send(arcos::cmd::batteryinfo(1));
    r.send(arcos::command_packet(static_cast<arcos::command>(200), 5));
    r.send(arcos::command_packet(arcos::command::iorequest, 1));
    CHECK(r.got.empty());
    CHECK(r.server.stats().unknown == 3);
    CHECK(r.server.is_open());
    r.run(0.3);
    CHECK(r.sip_count() == 3);
    // A command that needs an integer but has none is ignored too.
    r.send(arcos::command_packet(arcos::command::vel));
    CHECK(r.server.stats().ignored >= 1);
}

TEST_CASE("server: CLOSE stops the stream and the motors and resets the settings") {
    rig r;
    r.connect();
    r.send(arcos::cmd::setv(400));
    r.send(arcos::cmd::sonar(false));
    r.send(arcos::cmd::vel(300));
    r.run(2.0);
    REQUIRE(r.bot.velocity() == doctest::Approx(0.3));
    SUBCASE("bare CLOSE (p2os)") { r.send(arcos::cmd::close()); }
    SUBCASE("CLOSE 1 (ARIA)") { r.send(arcos::command_packet(arcos::command::close, 1)); }
    CHECK(r.server.state() == sim::server_state::sync0);
    CHECK((r.server.take_events() & sim::server_event::closed) != 0);
    CHECK_FALSE(r.bot.motors_enabled());
    const auto sips = r.sip_count();
    r.run(1.0);
    CHECK(r.sip_count() == sips);
    CHECK(r.bot.velocity() == 0);
    CHECK(r.bot.limits().trans_vel_max == doctest::Approx(1.0));
    CHECK(r.bot.sonar_on());
    // A new session starts from scratch: motors off, odometry at 0.
    r.connect(false);
    r.run(0.1);
    const auto s = r.last_sip();
    CHECK_FALSE(s.motors_enabled);
    CHECK(s.xpos == 0);
    CHECK(s.sonar_count == 16);
}

TEST_CASE("server: SIP fields") {
    rig r;
    r.connect();
    SUBCASE("odometry in the p3dx-sh factors") {
        r.send(arcos::cmd::move(1000));
        r.run(5.0);
        auto s = r.last_sip();
        CHECK(s.type == 0x32);
        CHECK(std::abs(s.xpos - 1000) <= 2);  // DistConvFactor 1.0: mm
        CHECK(s.ypos == 0);
        CHECK(s.thpos == 0);
        r.send(arcos::cmd::head(90));
        r.run(3.0);
        s = r.last_sip();
        CHECK(std::abs(s.thpos - 1024) <= 3);  // 4096 per turn
        // The counters wrap at 15 bits.
        r.bot.set_odometry({40.0, -1.0, 0});
        r.run(0.1);
        s = r.last_sip();
        CHECK(s.xpos == (40000 & 0x7FFF));
        CHECK(s.ypos == ((0x10000 - 1000) & 0x7FFF));
        // SETO: odometry back to 0 (bare, p2os's type byte only, or AMRISim's three ints).
        r.send(arcos::cmd::seto());
        r.run(0.1);
        CHECK(r.last_sip().xpos == 0);
        r.send(*arcos::packet_writer{7}.u8(arcos::arg_type_positive).finish());
        CHECK(r.bot.odometry() == sim::pose2{});
        r.send(*arcos::packet_writer{7}.u8(arcos::arg_type_positive).i16(500).i16(-250).i16(90).finish());
        CHECK(r.bot.odometry().x == doctest::Approx(0.5));
        CHECK(r.bot.odometry().y == doctest::Approx(-0.25));
        CHECK(r.bot.odometry().th == doctest::Approx(std::numbers::pi / 2));
    }
    SUBCASE("type, wheel speeds and rotation while moving") {
        r.send(arcos::cmd::vel(300));
        r.send(arcos::cmd::rvel(-20));
        r.run(2.0);
        const auto s = r.last_sip();
        CHECK(s.type == 0x33);
        CHECK(s.vel == doctest::Approx(0.3).epsilon(0.01));
        CHECK(s.rot_vel_reported);
        CHECK(s.rot_vel * sim::rad_to_deg == doctest::Approx(-20).epsilon(0.01));
        // Wheels by DiffConvFactor: 300 -+ rad(20) / 0.0056 = 362 / 238 mm/s (AMRISim showed 362 / 237).
        CHECK(std::abs(s.left_vel * 1000 - 362) <= 1);
        CHECK(std::abs(s.right_vel * 1000 - 238) <= 1);
        CHECK(s.battery == doctest::Approx(13.0).epsilon(0.01));
        CHECK(s.battery_x10);
    }
    SUBCASE("flags: motors and sonar") {
        r.run(0.1);
        auto s = r.last_sip();
        CHECK(s.flags == 0x001F);
        CHECK(s.sonar_count == 16);
        r.send(arcos::cmd::sonar(false));
        r.run(0.1);
        s = r.last_sip();
        CHECK(s.flags == 0x0001);
        CHECK(s.sonar_count == 0);
        r.send(arcos::cmd::sonar(true));
        r.send(arcos::cmd::enable(false));
        r.run(0.1);
        CHECK(r.last_sip().flags == 0x001E);
    }
    SUBCASE("gripper state and DIGIN") {
        r.run(0.1);
        auto s = r.last_sip();
        CHECK(s.grip_state == 0x21);
        CHECK(s.paddles == arcos::paddle_state::open);
        CHECK(s.lift == arcos::lift_state::down);
        r.send(arcos::cmd::gripper(arcos::gripper_command::close));
        r.run(0.5);
        CHECK(r.last_sip().paddles == arcos::paddle_state::moving);
        r.run(0.7);
        s = r.last_sip();
        CHECK(s.paddles == arcos::paddle_state::closed);
        CHECK((s.digin & (arcos::digin_left_paddle | arcos::digin_right_paddle)) == 0);
        // GRIPREQUEST 1: one 0xE0 packet; 2: one every cycle; 0: none.
        r.send(arcos::command_packet(arcos::command::griprequest, 1));
        auto g = r.of_type(0xE0);
        REQUIRE(g.size() == 1);
        CHECK(of(g[0].data()) == std::vector<std::uint8_t>{1, s.digin, 10});
        r.send(arcos::command_packet(arcos::command::griprequest, 2));
        r.run(0.5);
        CHECK(r.of_type(0xE0).size() == 6);
        r.send(arcos::command_packet(arcos::command::griprequest, 0));
        r.run(0.5);
        CHECK(r.of_type(0xE0).size() == 6);
    }
    SUBCASE("sonar ranges") {
        r.run(0.1);
        const auto s = r.last_sip();
        for (std::size_t i = 0; i != 16; ++i) {
            CHECK(s.sonar[i].fresh);
            CHECK(s.sonar[i].range == 5.0);
        }
    }
}

TEST_CASE("server: sonar readings are split so that N stays within the limit") {
    sim::server_options so;
    so.sip_limit = 60;  // room for 8 readings next to the ARCOS fixed fields
    rig r{sim_test::wall_at(2.0), {}, so};
    r.connect();
    r.run(0.4);
    REQUIRE(r.sip_count() == 4);
    std::vector<std::set<int>> seen;
    for (const auto& p : r.got) {
        CHECK(p.wire()[2] <= 60);
        arcos::robot_state s;
        REQUIRE(arcos::decode_sip(p.view(), arcos::p3dx_sh, s) == arcos::sip_status::ok);
        CHECK(s.sonar_count == 8);
        std::set<int> fresh;
        for (int i = 0; i != 16; ++i) {
            if (s.sonar[i].fresh) fresh.insert(i);
        }
        seen.push_back(fresh);
    }
    CHECK(seen[0] == std::set<int>{0, 1, 2, 3, 4, 5, 6, 7});
    CHECK(seen[1] == std::set<int>{8, 9, 10, 11, 12, 13, 14, 15});
    CHECK(seen[2] == seen[0]);
    // The default limit takes all 16 in each SIP.
    rig d{sim_test::wall_at(2.0)};
    d.connect();
    d.run(0.1);
    REQUIRE(d.sip_count() == 1);
    CHECK(d.got[0].wire()[2] <= 200);
    const auto s = d.last_sip();
    CHECK(s.sonar_count == 16);
    CHECK(s.sonar[3].range == doctest::Approx((2.0 - 0.166) / std::cos(10 * sim::deg_to_rad)).epsilon(0.001));
}

TEST_CASE("server: motion commands over the wire") {
    rig r;
    r.connect();
    SUBCASE("VEL2 with a negative left wheel (ARIA packs it as a negative int)") {
        r.send(arcos::cmd::vel2(-100, 300));
        CHECK(r.bot.wheel_mode());
        r.run(3.0);
        CHECK(r.bot.velocity() == doctest::Approx(0.1));
        CHECK(r.bot.rot_velocity() == doctest::Approx(200 * 0.0056));
    }
    SUBCASE("DHEAD and DCHEAD") {
        r.send(arcos::cmd::dhead(45));
        r.run(3.0);
        CHECK(r.bot.odometry().th * sim::rad_to_deg == doctest::Approx(45).epsilon(0.01));
        r.send(arcos::command_packet(arcos::command::dchead, -90));
        r.run(3.0);
        CHECK(r.bot.odometry().th * sim::rad_to_deg == doctest::Approx(-45).epsilon(0.01));
    }
    SUBCASE("STOP and E_STOP") {
        r.send(arcos::cmd::vel(500));
        r.run(3.0);
        r.send(arcos::cmd::stop());
        r.run(0.5);
        CHECK(r.bot.velocity() == doctest::Approx(0.2).epsilon(0.01));
        r.send(arcos::cmd::e_stop());
        r.run(0.1);
        CHECK(r.bot.velocity() == 0);
        CHECK(r.bot.motors_enabled());
    }
    SUBCASE("SIM_SET_POSE and BATTEST") {
        r.send(arcos::cmd::sim_set_pose(1000, 2000, 90));
        CHECK(r.bot.true_pose().x == doctest::Approx(1.0));
        CHECK(r.bot.true_pose().y == doctest::Approx(2.0));
        CHECK(r.bot.true_pose().th == doctest::Approx(std::numbers::pi / 2));
        CHECK(r.bot.odometry() == sim::pose2{});
        r.send(arcos::command_packet(arcos::command::battest, 115));
        r.run(0.1);
        CHECK(r.last_sip().battery == doctest::Approx(11.5));
    }
}

TEST_CASE("server: disconnect ends the session") {
    rig r;
    r.connect();
    r.send(arcos::cmd::vel(300));
    r.run(1.0);
    r.link.disconnect();
    CHECK(r.server.state() == sim::server_state::sync0);
    CHECK_FALSE(r.bot.motors_enabled());
    CHECK(r.server.pending() == 0);
}

TEST_CASE("server: in the apartment, fetch the cup to the kitchen over ARCOS") {
    static sim::world w;
    const auto e = sim::load_world_file(BORG_SIM_WORLDS_DIR "/apartment.world", w);
    REQUIRE(e.ok());
    static rig r{w};
    r.connect();
    const auto go = [&](const arcos::packet& p, double seconds) {
        r.send(p);
        r.run(seconds);
        CHECK_FALSE(r.bot.stalled());
    };
    // Along the hallway to below the living-room door, then north to the table.
    go(arcos::cmd::move(2750), 8);
    go(arcos::cmd::move(2750), 8);
    go(arcos::cmd::head(90), 3);
    go(arcos::cmd::move(2850), 8);
    const auto* table = w.find_location("table");
    CHECK(r.bot.true_pose().x == doctest::Approx(table->position.x).epsilon(0.005));
    CHECK(r.bot.true_pose().y == doctest::Approx(table->position.y).epsilon(0.005));
    // The cup is between the paddles, 0.35 m ahead: the outer beam sees it.
    CHECK((r.last_sip().digin & arcos::digin_outer_beam) != 0);
    CHECK((r.last_sip().digin & arcos::digin_inner_beam) == 0);
    CHECK(r.bot.between_paddles(r.bot.object_position(0)));
    go(arcos::cmd::gripper(arcos::gripper_command::close), 1.5);
    REQUIRE(r.bot.held_object() == w.object_index("cup"));
    go(arcos::cmd::gripper(arcos::gripper_command::lift_up), 2.5);
    // West past the table's legs, north a little, west through the kitchen door.
    go(arcos::cmd::head(180), 3);
    go(arcos::cmd::move(1500), 6);
    go(arcos::cmd::head(90), 3);
    go(arcos::cmd::move(650), 4);
    go(arcos::cmd::head(180), 3);
    go(arcos::cmd::move(3000), 8);
    const auto* kitchen = w.find_location("kitchen");
    CHECK(sim::distance(r.bot.true_pose().position(), kitchen->position) < 0.05);
    go(arcos::cmd::gripper(arcos::gripper_command::open), 1.5);
    CHECK(r.bot.held_object() == -1);
    CHECK(sim::distance(r.bot.object_position(0), kitchen->position) < 0.5);
    // The sonar see the kitchen: the counter is 1.9 m north of the robot.
    const auto s = r.last_sip();
    CHECK(s.sonar[0].range < 5.0);
    CHECK(s.sonar[7].range < 5.0);
}
