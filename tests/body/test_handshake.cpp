// The handshake's packets and the robot description: the SYNC echoes,
// AMRISim's SYNC2 reply byte for byte, the CONFIG packet both ways, and
// the parameter table.
#include <cmath>
#include <numbers>
#include <string>

#include <doctest/doctest.h>

#include "arcos_test_util.hpp"
#include "borg/body/arcos/commands.hpp"
#include "borg/body/arcos/config_packet.hpp"
#include "borg/body/arcos/identity.hpp"
#include "borg/body/arcos/robot_params.hpp"

namespace arcos = borg::body::arcos;
using arcos_test::bytes;
using arcos_test::cat;
using arcos_test::hex;
using arcos_test::of;
using doctest::Approx;

namespace {

bytes text(std::string_view s) { return {s.begin(), s.end()}; }

}  // namespace

TEST_CASE("SYNC0 and SYNC1 are echoed as the same bytes") {
    CHECK(arcos::sync_echo(0) == arcos::cmd::sync0());
    CHECK(arcos::sync_echo(1) == arcos::cmd::sync1());
    CHECK(of(arcos::sync_echo(1)) == hex("fa fb 03 01 00 01"));
}

TEST_CASE("the SYNC2 reply: AMRISim's bytes, checksum 5f52") {
    // N = 1 + 8 + 8 + 8 + 2 = 27 = 0x1b.
    using namespace std::string_view_literals;
    const bytes expected = cat({hex("fa fb 1b 02"), text("AMRISim\0Pioneer\0p3dx-sh\0"sv), hex("5f 52")});
    const auto reply = arcos::encode_sync2_reply("AMRISim", "p3dx-sh");
    REQUIRE(reply);
    CHECK(arcos_test::to_hex(of(*reply)) == arcos_test::to_hex(expected));

    const auto who = arcos::parse_sync2_reply(reply->view());
    REQUIRE(who);
    CHECK(who->name == "AMRISim");
    CHECK(who->robot_class == "Pioneer");
    CHECK(who->subclass == "p3dx-sh");
    CHECK(arcos::find_params(who->subclass) == &arcos::p3dx_sh);
}

TEST_CASE("the SYNC2 reply: other names, and what is not one") {
    const auto ms = arcos::encode_sync2_reply("MobileSim", "p3at-sh");
    REQUIRE(ms);
    CHECK(arcos::parse_sync2_reply(ms->view())->subclass == "p3at-sh");
    // A missing last NUL is forgiven, a missing string is not.
    using namespace std::string_view_literals;
    const auto no_nul = arcos::packet_writer{2}.chars("a\0b\0c"sv).finish();
    REQUIRE(arcos::parse_sync2_reply(no_nul->view()));
    CHECK(arcos::parse_sync2_reply(no_nul->view())->subclass == "c");
    const auto two = arcos::packet_writer{2}.cstring("a").cstring("b").finish();
    CHECK_FALSE(arcos::parse_sync2_reply(two->view()));
    CHECK_FALSE(arcos::parse_sync2_reply(arcos::cmd::sync2().view()));  // the bare command
    CHECK_FALSE(arcos::parse_sync2_reply(arcos::cmd::sync1().view()));
    CHECK_FALSE(arcos::encode_sync2_reply(std::string(190, 'n'), "p3dx-sh"));
}

TEST_CASE("CONFIG: the default packet has non-zero limits and ARIA's field order") {
    const arcos::robot_config c;
    const auto p = arcos::encode_config(c);
    REQUIRE(p);
    CHECK(p->type() == 0x20);
    CHECK(p->wire()[2] == 123);
    const auto d = p->data();
    // "Pioneer\0p3dx-sh\0borg\0" is 21 bytes, then one byte, then the tops.
    CHECK(arcos_test::bytes(d.begin(), d.begin() + 21) == text(std::string_view("Pioneer\0p3dx-sh\0borg\0", 21)));
    CHECK(arcos_test::bytes(d.begin() + 22, d.begin() + 32) == hex("f4 01 98 08 0f 27 0f 27 90 01"));
    // name "borg\0" at 32, SIP cycle 100 at 37, ..., watchdog 2000 ms at 49.
    CHECK(d[37] == 100);
    CHECK(arcos_test::bytes(d.begin() + 49, d.begin() + 51) == hex("d0 07"));
    // The current limits follow the joystick speeds.
    CHECK(arcos_test::bytes(d.begin() + 60, d.begin() + 68) == hex("64 00 e8 03 64 00 64 00"));

    CHECK(c.rot_vel_top > 0);
    CHECK(c.trans_vel_top > 0);
    CHECK(c.rot_acc_top > 0);
    CHECK(c.trans_acc_top > 0);
    CHECK(c.rot_vel_max > 0);
    CHECK(c.trans_vel_max > 0);
    CHECK(c.rot_accel > 0);
    CHECK(c.rot_decel > 0);
    CHECK(c.trans_accel > 0);
    CHECK(c.trans_decel > 0);
}

TEST_CASE("CONFIG: encode then parse gives every field back") {
    arcos::robot_config c;
    c.name = "sim-1";
    c.serial = "12345";
    c.firmware_version = "1.2";
    c.drift_factor = -7;
    c.charge_threshold = 77;
    c.lat_decel = 66;
    c.gyro_type = 1;
    c.watchdog = 1500;
    const auto p = arcos::encode_config(c);
    REQUIRE(p);
    const auto got = arcos::parse_config(p->view());
    REQUIRE(got);
    CHECK(got->robot_class == "Pioneer");
    CHECK(got->subclass == "p3dx-sh");
    CHECK(got->serial == "12345");
    CHECK(got->name == "sim-1");
    CHECK(got->firmware_version == "1.2");
    CHECK(got->rot_vel_top == c.rot_vel_top);
    CHECK(got->trans_vel_top == c.trans_vel_top);
    CHECK(got->rot_acc_top == c.rot_acc_top);
    CHECK(got->trans_acc_top == c.trans_acc_top);
    CHECK(got->watchdog == 1500);
    CHECK(got->rear_sonar == 1);
    CHECK(got->trans_vel_max == c.trans_vel_max);
    CHECK(got->trans_decel == c.trans_decel);
    CHECK(got->drift_factor == -7);
    CHECK(got->gyro_type == 1);
    CHECK(got->lat_decel == 66);
    CHECK(got->charge_threshold == 77);
    CHECK(got->optional_fields == 21);
}

TEST_CASE("CONFIG: a shorter packet reads as far as it goes") {
    // Everything through trans KI, then the bumper counts only.
    arcos::packet_writer w{0x20};
    w.cstring("Pioneer").cstring("p3dx").cstring("S").u8(0);
    for (int i = 0; i != 5; ++i) w.u16(static_cast<std::uint16_t>(100 + i));
    w.cstring("old").u8(100).u8(0).u8(0);
    w.u16(1).u16(1).u8(1);           // gripper, front sonar, rear sonar (a byte)
    w.u16(0).u16(0).u16(2000).u8(0);  // low battery, rev count, watchdog, normal MPACS (a byte)
    for (int i = 0; i != 16; ++i) w.u16(static_cast<std::uint16_t>(i));  // stall .. trans KI (15)
    w.u8(5).u8(5);
    const auto packet = w.finish();  // kept: the strings view it
    REQUIRE(packet);
    const auto got = arcos::parse_config(packet->view());
    REQUIRE(got);
    CHECK(got->rot_vel_top == 100);
    CHECK(got->pwm_max == 104);
    CHECK(got->name == "old");
    CHECK(got->trans_ki == 15);
    CHECK(got->watchdog == 2000);
    CHECK(got->front_bumps == 5);
    CHECK(got->rear_bumps == 5);
    CHECK(got->charger == 0);
    CHECK(got->firmware_version.empty());
    CHECK(got->optional_fields == 2);

    arcos::packet_writer cut{0x20};
    cut.cstring("Pioneer").cstring("p3dx").cstring("S").u8(0).u16(1);
    CHECK_FALSE(arcos::parse_config(cut.finish()->view()));
    CHECK_FALSE(arcos::parse_config(arcos::cmd::pulse().view()));
}

TEST_CASE("robot parameters: the conversion factors per subclass") {
    struct row {
        const arcos::robot_params* p;
        double dist, range, diff;
    };
    const row rows[] = {
        {&arcos::p3dx_sh, 1.0, 1.0, 0.0056}, {&arcos::p3dx, 0.485, 1.0, 0.0056},
        {&arcos::p2dx, 0.84, 0.268, 0.0056}, {&arcos::p2de, 0.969, 0.268, 0.0056},
        {&arcos::p3at_sh, 1.0, 1.0, 0.0034}, {&arcos::amigo_sh, 1.0, 1.0, 0.011},
    };
    for (const auto& r : rows) {
        CAPTURE(r.p->subclass);
        CHECK(r.p->dist_conv == r.dist);
        CHECK(r.p->range_conv == r.range);
        CHECK(r.p->diff_conv == r.diff);
        CHECK(r.p->angle_conv == 0.001534);
        CHECK(r.p->angle_conv * 4096 == Approx(2 * std::numbers::pi).epsilon(0.0001));
        CHECK(r.p->vel_conv == 1.0);
        CHECK(r.p->vel2_divisor == 20.0);
        CHECK(arcos::find_params(r.p->subclass) == r.p);
    }
    CHECK(arcos::find_params("P3DX-SH") == &arcos::p3dx_sh);
    CHECK(arcos::find_params("p3dx-s") == nullptr);
    CHECK(arcos::find_params("amigo") == nullptr);  // the old AmigoBot has other factors
    static_assert(arcos::find_params("p3at-sh") == &arcos::p3at_sh);
}

TEST_CASE("robot parameters: the p3dx-sh body and its 16 sonar") {
    const auto& p = arcos::p3dx_sh;
    CHECK(p.max_velocity == 2200);
    CHECK(p.max_rot_velocity == 500);
    CHECK(p.max_velocity_si() == Approx(2.2));
    CHECK(p.radius == 250);
    CHECK(p.width == 425);
    CHECK(p.length_front + p.length_rear == 511);
    CHECK(p.length() == Approx(0.511));
    REQUIRE(p.sonar.size() == 16);
    const int front[8] = {90, 50, 30, 10, -10, -30, -50, -90};
    const int rear[8] = {-90, -130, -150, -170, 170, 150, 130, 90};
    for (std::size_t i = 0; i != 8; ++i) {
        CAPTURE(i);
        CHECK(p.sonar[i].heading_deg == front[i]);
        CHECK(p.sonar[8 + i].heading_deg == rear[i]);
        CHECK(p.sonar[i].x_mm > 0);
        CHECK(p.sonar[8 + i].x_mm < 0);
        // Mirror images across the x axis.
        CHECK(p.sonar[i].x_mm == p.sonar[7 - i].x_mm);
        CHECK(p.sonar[i].y_mm == -p.sonar[7 - i].y_mm);
        CHECK(p.sonar[8 + i].x_mm == p.sonar[15 - i].x_mm);
        CHECK(p.sonar[8 + i].y_mm == -p.sonar[15 - i].y_mm);
    }
    CHECK(p.sonar[3].x() == Approx(0.166));
    CHECK(p.sonar[0].heading() == Approx(std::numbers::pi / 2));
    // Every disc lies on the body's outline, give or take.
    for (const auto& s : p.sonar) CHECK(std::hypot(s.x_mm, s.y_mm) < p.radius + 50);
}
