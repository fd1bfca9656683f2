// Client commands: the builders' bytes, VEL2's packing (a negative left
// wheel makes the whole argument negative), and the server-side reading of
// every shape real clients send.
#include <cstdint>
#include <string_view>

#include <doctest/doctest.h>

#include "arcos_test_util.hpp"
#include "borg/body/arcos/commands.hpp"

namespace arcos = borg::body::arcos;
using arcos::command;
using arcos_test::hex;
using arcos_test::of;

namespace {

arcos::client_command parse(const arcos::packet& p) { return arcos::parse_command(p.view()); }

arcos::client_command parse_bytes(const arcos_test::bytes& b) {
    const auto v = arcos::packet_view::from_wire(b);
    REQUIRE(v);
    return arcos::parse_command(*v);
}

/// A command packet with these data bytes after the command byte.
arcos::packet raw(command c, const arcos_test::bytes& data) {
    const auto p = arcos::packet_writer{static_cast<std::uint8_t>(c)}.bytes(data).finish();
    REQUIRE(p);
    return *p;
}

static_assert(static_cast<int>(command::sync0) == 0 && static_cast<int>(command::pulse) == 0);
static_assert(static_cast<int>(command::open) == 1 && static_cast<int>(command::close) == 2);
static_assert(static_cast<int>(command::enable) == 4 && static_cast<int>(command::seto) == 7);
static_assert(static_cast<int>(command::vel) == 11 && static_cast<int>(command::config) == 18);
static_assert(static_cast<int>(command::rvel) == 21 && static_cast<int>(command::sonar) == 28);
static_assert(static_cast<int>(command::stop) == 29 && static_cast<int>(command::vel2) == 32);
static_assert(static_cast<int>(command::gripper) == 33 && static_cast<int>(command::gripperval) == 36);
static_assert(static_cast<int>(command::bumpstall) == 44 && static_cast<int>(command::e_stop) == 55);
static_assert(static_cast<int>(command::batteryinfo) == 62 && static_cast<int>(command::sim_set_pose) == 224);
static_assert(static_cast<int>(arcos::gripper_command::halt) == 15);
static_assert(static_cast<int>(arcos::gripper_command::lift_carry) == 17);

}  // namespace

TEST_CASE("builders: bare commands") {
    CHECK(of(arcos::cmd::sync0()) == hex("fa fb 03 00 00 00"));
    CHECK(of(arcos::cmd::sync1()) == hex("fa fb 03 01 00 01"));
    CHECK(of(arcos::cmd::sync2()) == hex("fa fb 03 02 00 02"));
    CHECK(of(arcos::cmd::open()) == hex("fa fb 03 01 00 01"));
    CHECK(of(arcos::cmd::stop()) == hex("fa fb 03 1d 00 1d"));
    CHECK(of(arcos::cmd::e_stop()) == hex("fa fb 03 37 00 37"));
    CHECK(of(arcos::cmd::seto()) == hex("fa fb 03 07 00 07"));
}

TEST_CASE("builders: integer commands carry the number and the argument") {
    struct expect {
        arcos::packet p;
        command c;
        int value;
    };
    const expect all[] = {
        {arcos::cmd::enable(false), command::enable, 0},
        {arcos::cmd::seta(-500), command::seta, -500},
        {arcos::cmd::setv(2200), command::setv, 2200},
        {arcos::cmd::setrv(500), command::setrv, 500},
        {arcos::cmd::setra(100), command::setra, 100},
        {arcos::cmd::vel(-300), command::vel, -300},
        {arcos::cmd::rvel(20), command::rvel, 20},
        {arcos::cmd::rotate(-15), command::rotate, -15},
        {arcos::cmd::head(-90), command::head, -90},
        {arcos::cmd::dhead(45), command::dhead, 45},
        {arcos::cmd::move(-5000), command::move, -5000},
        {arcos::cmd::sonar(true), command::sonar, 1},
        {arcos::cmd::config(), command::config, 1},
        {arcos::cmd::bumpstall(arcos::bumpstall_mode::both), command::bumpstall, 3},
        {arcos::cmd::gripper(arcos::gripper_command::deploy), command::gripper, 8},
        {arcos::cmd::gripperval(-25), command::gripperval, -25},
        {arcos::cmd::batteryinfo(1), command::batteryinfo, 1},
        {arcos::command_packet(command::open, 1), command::open, 1},
        {arcos::command_packet(command::close, 1), command::close, 1},
    };
    for (const auto& e : all) {
        const auto c = parse(e.p);
        CAPTURE(static_cast<int>(e.c));
        CHECK(c.command() == e.c);
        CHECK(c.has_int);
        CHECK(c.value == e.value);
        CHECK(e.p.size() == 9);
    }
    CHECK(of(arcos::cmd::gripper(arcos::gripper_command::open)) == hex("fa fb 06 21 3b 01 00 22 3b"));
}

TEST_CASE("builders: integer arguments are clamped to ARIA's signed 16-bit range") {
    CHECK(parse(arcos::cmd::vel(100000)).value == 32767);
    CHECK(parse(arcos::cmd::vel(-100000)).value == -32768);
    const auto c = parse(arcos::cmd::vel(-100000));
    CHECK(c.arg_type == arcos::arg_type_negative);
    CHECK(c.magnitude == 0x8000);
    // Unsigned arguments keep all 16 bits.
    const auto u = parse(arcos::command_packet_uint(command::sonarcycle, 40000));
    CHECK(u.arg_type == arcos::arg_type_positive);
    CHECK(u.magnitude == 40000);
}

TEST_CASE("VEL2: a negative left wheel makes the argument negative; the server splits it back") {
    // left -100 mm/s = -5 steps (0xFB), right 200 mm/s = 10 steps (0x0A):
    // 0xFB0A as a signed 16-bit number is -1270, sent as 0x1B and 1270 (0x04F6).
    // Checksum: 0x201B + 0xF604 = 0x1161F -> 0x161F.
    const auto p = arcos::cmd::vel2(-100, 200);
    CHECK(of(p) == hex("fa fb 06 20 1b f6 04 16 1f"));
    const auto c = parse(p);
    CHECK(c.has_int);
    CHECK(c.value == -1270);
    const auto w = arcos::vel2_of(c);
    REQUIRE(w);
    CHECK(w->left == -100.0);
    CHECK(w->right == 200.0);
}

TEST_CASE("VEL2: other signs, rounding, the divisor and clamping") {
    const auto split = [](const arcos::packet& p, double divisor = 20.0) {
        const auto w = arcos::vel2_of(parse(p), divisor);
        REQUIRE(w);
        return *w;
    };
    CHECK(split(arcos::cmd::vel2(100, -100)) == arcos::wheel_speeds{100, -100});
    CHECK(parse(arcos::cmd::vel2(100, -100)).arg_type == arcos::arg_type_positive);
    CHECK(split(arcos::cmd::vel2(-20, -20)) == arcos::wheel_speeds{-20, -20});
    CHECK(parse(arcos::cmd::vel2(-20, -20)).value == -1);
    CHECK(split(arcos::cmd::vel2(0, 0)) == arcos::wheel_speeds{0, 0});
    CHECK(split(arcos::cmd::vel2(29, 31)) == arcos::wheel_speeds{20, 40});     // to the nearest step
    CHECK(split(arcos::cmd::vel2(-30, 30)) == arcos::wheel_speeds{-40, 40});   // halves away from zero
    CHECK(split(arcos::cmd::vel2(5000, -5000)) == arcos::wheel_speeds{2540, -2560});  // a signed byte each
    CHECK(split(arcos::cmd::vel2(300, 150, 10), 10) == arcos::wheel_speeds{300, 150});
    CHECK_FALSE(arcos::vel2_of(parse(arcos::cmd::vel(1))));
    static_assert(arcos::vel2_arg(-100, 200) == -1270);
    static_assert(arcos::vel2_split(-1270) == arcos::wheel_speeds{-100, 200});
}

TEST_CASE("DIGOUT: mask in the high byte, values in the low byte") {
    const auto c = parse(arcos::cmd::digout(0x0F, 0x05));
    CHECK(c.value == 0x0F05);
    const auto n = parse(arcos::cmd::digout(0xFF, 0x00));  // 0xFF00 is negative as a signed number
    CHECK(n.arg_type == arcos::arg_type_negative);
    CHECK(static_cast<std::uint16_t>(n.value) == 0xFF00);
}

TEST_CASE("parse_command: OPEN, CLOSE, PULSE, CONFIG bare or with an integer") {
    for (const command c : {command::open, command::close, command::pulse, command::config}) {
        CAPTURE(static_cast<int>(c));
        const auto bare = parse(arcos::command_packet(c));
        CHECK(bare.is(c));
        CHECK_FALSE(bare.has_int);
        CHECK(bare.arg_type == 0);
        CHECK(bare.int_or(1) == 1);
        const auto one = parse(arcos::command_packet(c, 1));
        CHECK(one.is(c));
        CHECK(one.has_int);
        CHECK(one.value == 1);
    }
    CHECK(parse_bytes(hex("fa fb 03 01 00 01")).is(command::open));
}

TEST_CASE("parse_command: SETO bare, with a type byte and no value (p2os), with three values (AMRISim)") {
    const auto bare_packet = arcos::cmd::seto();
    const auto bare = parse(bare_packet);
    CHECK_FALSE(bare.has_int);
    CHECK(arcos::seto_pose(bare) == arcos::pose_args{});

    const auto p2os_packet = raw(command::seto, {0x3B});  // kept: a client_command views its packet
    const auto p2os = parse(p2os_packet);
    CHECK(p2os.is(command::seto));
    CHECK(p2os.arg_type == 0x3B);
    CHECK_FALSE(p2os.has_int);
    CHECK(arcos::seto_pose(p2os) == arcos::pose_args{});

    // Type byte, then x 1000, y -500, th 90 as plain 2-byte integers.
    const auto sim_packet = raw(command::seto, hex("3b e8 03 0c fe 5a 00"));
    const auto sim = parse(sim_packet);
    CHECK(arcos::seto_pose(sim) == arcos::pose_args{1000, -500, 90});
}

TEST_CASE("parse_command: extra bytes after the argument are ignored") {
    const auto close_packet = raw(command::close, hex("3b 01 00 99 77"));
    const auto c = parse(close_packet);
    CHECK(c.is(command::close));
    CHECK(c.has_int);
    CHECK(c.value == 1);
    CHECK(c.args.size() == 5);
    const auto v = parse(raw(command::vel, hex("3b 2c 01 3b 00 00")));
    CHECK(v.value == 300);
}

TEST_CASE("parse_command: integers are rebuilt as signed 16-bit") {
    CHECK(parse(raw(command::vel, hex("1b 00 80"))).value == -32768);
    CHECK(parse(raw(command::vel, hex("1b 00 00"))).value == 0);
    CHECK(parse(raw(command::vel, hex("1b 01 00"))).value == -1);
    // A positive magnitude over 32767 reads as the signed number of its bits (as AMRISim reads it).
    const auto big = parse(raw(command::vel, hex("3b ff ff")));
    CHECK(big.value == -1);
    CHECK(big.magnitude == 0xFFFF);
    // Only one value byte: no integer.
    const auto half = parse(raw(command::vel, hex("3b 05")));
    CHECK(half.arg_type == 0x3B);
    CHECK_FALSE(half.has_int);
    // An unknown type byte: neither integer nor string, the bytes still there.
    const auto odd_packet = raw(command::vel, hex("99 05 00"));
    const auto odd = parse(odd_packet);
    CHECK_FALSE(odd.has_int);
    CHECK_FALSE(odd.has_string);
    CHECK(odd.args.size() == 3);
}

TEST_CASE("parse_command: string arguments") {
    const auto polling = arcos::command_packet(command::polling, "\x01\x02\x03");
    REQUIRE(polling);
    const auto c = parse(*polling);
    CHECK(c.has_string);
    CHECK(c.text() == "\x01\x02\x03");
    CHECK_FALSE(c.string_truncated);

    const auto with_nul = arcos::command_packet(command::sim_message, "hello", true);
    REQUIRE(with_nul);
    CHECK(with_nul->size() == 3 + 1 + 2 + 5 + 1 + 2);
    CHECK(parse(*with_nul).text() == "hello");

    const auto short_packet = raw(command::say, hex("2b 0a 61 62 63"));  // claims 10, has 3
    const auto short_text = parse(short_packet);
    CHECK(short_text.has_string);
    CHECK(short_text.string_truncated);
    CHECK(short_text.text() == "abc");

    const auto no_length_packet = raw(command::say, hex("2b"));
    const auto no_length = parse(no_length_packet);
    CHECK(no_length.has_string);
    CHECK(no_length.text().empty());

    CHECK_FALSE(arcos::command_packet(command::tty2, std::string_view(std::string(196, 'x'))));
    CHECK(arcos::command_packet(command::tty2, std::string_view(std::string(195, 'x'))));
}

TEST_CASE("SIM_SET_POSE: three 4-byte integers") {
    const auto packet = arcos::cmd::sim_set_pose(-123456, 7890, -45);
    const auto c = parse(packet);
    const auto pose = arcos::sim_set_pose_of(c);
    REQUIRE(pose);
    CHECK(*pose == arcos::pose_args{-123456, 7890, -45});
    CHECK_FALSE(arcos::sim_set_pose_of(parse(arcos::cmd::vel(1))));
}
