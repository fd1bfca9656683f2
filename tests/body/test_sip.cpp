// The standard SIP: AMRISim's captured packet field by field and byte for
// byte, the numbers it showed while driving, round trips through the
// encoder (negative speeds, every layout, sonar split over SIPs), and a
// long drive whose wrapping counters the odometry follows.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <type_traits>
#include <utility>
#include <vector>

#include <boost/pfr.hpp>
#include <doctest/doctest.h>

#include "arcos_test_util.hpp"
#include "borg/body/arcos/decoder.hpp"
#include "borg/body/arcos/odometry.hpp"
#include "borg/body/arcos/sip.hpp"
#include "borg/body/arcos/sip_encoder.hpp"
#include "borg/select/random.hpp"

namespace arcos = borg::body::arcos;
using arcos_test::hex;
using arcos_test::of;
using doctest::Approx;

namespace {

constexpr double deg = std::numbers::pi / 180.0;

/// AMRISim's SIP for an idle p3dx-sh with 16 sonar at 5000 mm (89 bytes).
const arcos_test::bytes captured = hex(
    "fafb5632 0000 0000 0000 0000 0000 82 0000 0000 1f00 00 10"
    "(00 8813)(01 8813)(02 8813)(03 8813)(04 8813)(05 8813)(06 8813)(07 8813)"
    "(08 8813)(09 8813)(0a 8813)(0b 8813)(0c 8813)(0d 8813)(0e 8813)(0f 8813)"
    "00 00 00 ff ff 8200 00 0000 0000 0000 81 00 e82b");

arcos::packet_view view_of(const arcos_test::bytes& b) {
    const auto v = arcos::packet_view::from_wire(b);
    REQUIRE(v);
    return *v;
}

arcos::robot_state decode(const arcos::packet& p, const arcos::robot_params& params = arcos::p3dx_sh) {
    arcos::robot_state s;
    REQUIRE(arcos::decode_sip(p.view(), params, s) == arcos::sip_status::ok);
    return s;
}

/// The fixed fields of a SIP, written by hand.
arcos::packet_writer sip_head(std::uint16_t x, std::uint16_t y, std::int16_t th, std::int16_t l, std::int16_t r,
                              std::uint8_t battery = 130, std::uint16_t stall = 0, std::uint16_t flags = 0x1F,
                              std::uint8_t compass = 0) {
    arcos::packet_writer w{0x32};
    w.u16(x).u16(y).i16(th).i16(l).i16(r).u8(battery).u16(stall).i16(0).u16(flags).u8(compass);
    return w;
}

/// Encoding and decoding a SIP are constant expressions.
constexpr double speed_after_round_trip() {
    arcos::robot_report r;
    r.left_vel = -0.25;
    r.right_vel = -0.25;
    const auto sip = arcos::encode_sip(r, arcos::p3dx_sh);
    arcos::robot_state s;
    if (arcos::decode_sip(sip.pkt.view(), arcos::p3dx_sh, s) != arcos::sip_status::ok) return 0;
    return s.vel;
}
static_assert(speed_after_round_trip() == -0.25);

}  // namespace

TEST_CASE("the captured AMRISim SIP is well formed: 89 bytes, N = 86, checksum e82b") {
    CHECK(captured.size() == 89);
    CHECK(captured[2] == 86);
    CHECK(arcos::checksum(arcos_test::bytes(captured.begin() + 3, captured.end() - 2)) == 0xE82B);
    CHECK(arcos::packet_view::from_wire(captured));
}

TEST_CASE("the captured AMRISim SIP, every field") {
    arcos::robot_state s;
    REQUIRE(arcos::decode_sip(view_of(captured), arcos::p3dx_sh, s) == arcos::sip_status::ok);
    CHECK(s.type == 0x32);
    CHECK(s.xpos == 0);
    CHECK(s.ypos == 0);
    CHECK(s.thpos == 0);
    CHECK(s.x == 0.0);
    CHECK(s.y == 0.0);
    CHECK(s.th == 0.0);
    CHECK(s.left_vel == 0.0);
    CHECK(s.right_vel == 0.0);
    CHECK(s.vel == 0.0);
    CHECK(s.rot_vel == 0.0);
    CHECK(s.rot_vel_reported);
    CHECK(s.battery == Approx(13.0));
    CHECK(s.battery_x10);
    CHECK(s.stall_bumpers == 0);
    CHECK_FALSE(s.left_stall);
    CHECK_FALSE(s.right_stall);
    CHECK(s.front_bumpers == 0);
    CHECK(s.rear_bumpers == 0);
    CHECK(s.control_raw == 0);
    CHECK(s.flags == 0x001F);
    CHECK(s.motors_enabled);  // AMRISim's; a real ARCOS starts with them off
    CHECK(s.sonar_arrays == 0x0F);
    CHECK(s.sonar_on);
    CHECK_FALSE(s.estop);
    CHECK_FALSE(s.charger_power_good);
    CHECK(s.compass_raw == 0);
    CHECK_FALSE(s.has_compass);
    CHECK(s.sonar_count == 16);
    CHECK(s.sonar_ignored == 0);
    for (std::size_t i = 0; i != arcos::max_sonar; ++i) {
        CAPTURE(i);
        CHECK(s.sonar[i].fresh == (i < 16));
        CHECK(s.sonar[i].seen == (i < 16));
        CHECK(s.sonar[i].range == (i < 16 ? 5.0 : 0.0));
    }
    CHECK(s.tail_fields == 12);  // GRIP_STATE through STATE OF CHARGE
    CHECK(s.has(arcos::sip_tail::state_of_charge));
    CHECK_FALSE(s.has(arcos::sip_tail::uc_time));
    CHECK(s.grip_state == 0);
    CHECK(s.paddles == arcos::paddle_state::none);
    CHECK(s.lift == arcos::lift_state::none);
    CHECK(s.anport == 0);
    CHECK(s.analog == 0);
    CHECK(s.digin == 0xFF);
    CHECK(s.digout == 0xFF);
    CHECK(s.charge == arcos::charge_state::not_charging);
    CHECK(s.fault_flags == 0);
    CHECK(s.lat_vel == 0.0);
    CHECK(s.temperature == -127);
    CHECK(s.state_of_charge == 0);
}

TEST_CASE("the encoder reproduces the captured SIP byte for byte") {
    arcos::robot_report r;  // defaults: 13.0 V, DIGIN/DIGOUT 0xFF, no temperature
    r.motors_enabled = true;
    r.sonar_arrays = 0x0F;
    std::vector<arcos::sonar_out> sonar;
    for (std::uint8_t i = 0; i != 16; ++i) sonar.push_back({i, 5.0});
    const auto sip = arcos::encode_sip(r, arcos::p3dx_sh, sonar);
    CHECK(sip.sonar_sent == 16);
    CHECK(arcos_test::to_hex(of(sip.pkt)) == arcos_test::to_hex(captured));
}

TEST_CASE("AMRISim driving at VEL 300, RVEL -20: the numbers it sent decode as they should") {
    // L VEL 362, R VEL 237, THPOS -284, ROTVEL -200; XPOS 245 on p3dx-sh.
    auto w = sip_head(245, 0, -284, 362, 237);
    w.u8(0);                                              // no sonar
    w.u8(0).u8(0).u8(0).u8(0xFF).u8(0xFF).u16(130).u8(0).i16(-200);  // through ROTVEL
    const auto p = w.finish();
    REQUIRE(p);
    const auto s = decode(*p);
    CHECK(s.left_vel == Approx(0.362));
    CHECK(s.right_vel == Approx(0.237));
    CHECK(s.vel == Approx(0.2995));
    CHECK(s.rot_vel_reported);
    CHECK(s.rot_vel == Approx(-20.0 * deg));
    CHECK(s.th / deg == Approx(-25.0).epsilon(0.01));  // -284 x 0.001534 rad = -24.96 deg
    CHECK(s.x == Approx(0.245));

    // Without ROTVEL the rotation comes from the wheels: (237 - 362) / 2 x 0.0056 rad/s.
    auto w2 = sip_head(245, 0, -284, 362, 237);
    w2.u8(0).u8(0).u8(0).u8(0).u8(0xFF).u8(0xFF);  // ends at DIGOUT, as P2OS does
    const auto s2 = decode(*w2.finish());
    CHECK_FALSE(s2.rot_vel_reported);
    CHECK(s2.rot_vel == Approx(-0.35));
    CHECK(s2.rot_vel / deg == Approx(-20.05).epsilon(0.001));
    CHECK_FALSE(s2.battery_x10);
    CHECK(s2.battery == Approx(13.0));
    CHECK(s2.charge == arcos::charge_state::unknown);
    CHECK(s2.tail_fields == 5);

    // The same 246 mm on AMRISim's p3dx model (DistConvFactor 0.485) was XPOS 507.
    const auto s3 = decode(*sip_head(507, 0, 0, 0, 0).u8(0).finish(), arcos::p3dx);
    CHECK(s3.x == Approx(0.2459).epsilon(0.001));
}

TEST_CASE("set_motion: wheel speeds from v and w by DiffConvFactor") {
    arcos::robot_report r;
    arcos::set_motion(r, 0.3, -20 * deg, arcos::p3dx_sh);
    // 20 deg/s = 0.349 rad/s; / 0.0056 = 62.3 mm/s either side of 300.
    CHECK(r.left_vel == Approx(0.3623).epsilon(0.001));
    CHECK(r.right_vel == Approx(0.2377).epsilon(0.001));
    const auto s = decode(arcos::encode_sip(r, arcos::p3dx_sh).pkt);
    CHECK(s.type == 0x33);  // moving
    CHECK(s.rot_vel == Approx(-20 * deg));
    // The rotation the wheels imply agrees with ROTVEL within the rounding of the wheels.
    CHECK((s.right_vel - s.left_vel) * 1000.0 / 2.0 * arcos::p3dx_sh.diff_conv == Approx(-20 * deg).epsilon(0.01));
}

TEST_CASE("encode then decode: negative speeds, bits, sonar and every field") {
    borg::select::splitmix64 rng{5};
    const auto uniform = [&](double lo, double hi) { return lo + (hi - lo) * rng.uniform(); };
    for (const arcos::robot_params* params : arcos::known_params) {
        CAPTURE(params->subclass);
        for (int i = 0; i != 200; ++i) {
            arcos::robot_report r;
            r.x = uniform(-100, 100);
            r.y = uniform(-100, 100);
            r.th = uniform(-20, 20);
            arcos::set_motion(r, uniform(-1.5, 1.5), uniform(-3, 3), *params);
            r.battery = uniform(10, 14);
            r.left_stall = rng.below(2);
            r.right_stall = rng.below(2);
            r.front_bumpers = static_cast<std::uint8_t>(rng.below(128));
            r.rear_bumpers = static_cast<std::uint8_t>(rng.below(128));
            r.motors_enabled = rng.below(2);
            r.sonar_arrays = static_cast<std::uint8_t>(rng.below(16));
            r.estop = rng.below(2);
            r.compass = static_cast<std::uint8_t>(rng.below(181));
            r.grip_state = static_cast<std::uint8_t>(rng.below(256));
            r.anport = static_cast<std::uint8_t>(rng.below(256));
            r.analog = static_cast<std::uint8_t>(rng.below(256));
            r.digin = static_cast<std::uint8_t>(rng.below(256));
            r.digout = static_cast<std::uint8_t>(rng.below(256));
            r.charge = static_cast<arcos::charge_state>(static_cast<int>(rng.below(6)) - 1);
            r.fault_flags = static_cast<std::uint16_t>(rng.below(65536));
            r.lat_vel = uniform(-0.5, 0.5);
            r.temperature = static_cast<std::int8_t>(static_cast<int>(rng.below(256)) - 128);
            r.state_of_charge = static_cast<std::uint8_t>(rng.below(101));
            r.uc_time = static_cast<std::uint32_t>(rng.next());
            r.flags3 = static_cast<std::uint32_t>(rng.next());
            std::vector<arcos::sonar_out> sonar;
            const auto readings = rng.below(17);
            for (std::uint64_t k = 0; k != readings; ++k) {
                sonar.push_back({static_cast<std::uint8_t>(rng.below(16)), uniform(0, 5)});
            }

            const auto sip = arcos::encode_sip(r, *params, sonar, arcos::sip_layout::full);
            REQUIRE(sip.sonar_sent == sonar.size());
            REQUIRE(sip.pkt.wire()[2] <= arcos::safe_count);
            const auto s = decode(sip.pkt, *params);

            const double pos_tol = params->dist_conv / 1000.0;  // one counter unit
            const auto wrapped = [&](double v) {
                const double range = 0x8000 * params->dist_conv / 1000.0;
                return v - range * std::floor(v / range);
            };
            CHECK(std::fabs(s.x - wrapped(r.x)) <= pos_tol);
            CHECK(std::fabs(s.y - wrapped(r.y)) <= pos_tol);
            CHECK(std::fabs(std::remainder(s.th - r.th, 2 * std::numbers::pi)) <= 0.002);
            CHECK(std::fabs(s.left_vel - r.left_vel) <= 0.0006);
            CHECK(std::fabs(s.right_vel - r.right_vel) <= 0.0006);
            CHECK(std::fabs(s.rot_vel - r.rot_vel) <= 0.06 * deg);
            CHECK(s.rot_vel_reported);
            CHECK(std::fabs(s.battery - r.battery) <= 0.051);
            CHECK(s.left_stall == r.left_stall);
            CHECK(s.right_stall == r.right_stall);
            CHECK(s.front_bumpers == r.front_bumpers);
            CHECK(s.rear_bumpers == r.rear_bumpers);
            CHECK(s.motors_enabled == r.motors_enabled);
            CHECK(s.sonar_arrays == r.sonar_arrays);
            CHECK(s.estop == r.estop);
            CHECK(s.compass_raw == r.compass);
            CHECK(s.type == ((s.left_vel != 0 || s.right_vel != 0 || s.rot_vel != 0) ? 0x33 : 0x32));
            CHECK(s.sonar_count == sonar.size());
            for (const auto& so : sonar) {
                CHECK(s.sonar[so.number].fresh);
            }
            if (!sonar.empty()) {
                // The last reading of a number wins.
                const auto& last = sonar.back();
                CHECK(std::fabs(s.sonar[last.number].range - last.range) <= params->range_conv / 1000.0);
            }
            CHECK(s.tail_fields == arcos::sip_tail_count);
            CHECK(s.grip_state == r.grip_state);
            CHECK(s.anport == r.anport);
            CHECK(s.analog == r.analog);
            CHECK(s.digin == r.digin);
            CHECK(s.digout == r.digout);
            CHECK(s.charge == r.charge);
            CHECK(s.fault_flags == r.fault_flags);
            CHECK(std::fabs(s.lat_vel - r.lat_vel) <= 0.0006);
            CHECK(s.temperature == r.temperature);
            CHECK(s.state_of_charge == r.state_of_charge);
            CHECK(s.uc_time == r.uc_time);
            CHECK(s.flags3 == r.flags3);
        }
    }
}

TEST_CASE("encode: each layout stops where it says, and the decoder falls back") {
    arcos::robot_report r;
    r.battery = 12.3;
    arcos::set_motion(r, -0.4, 0.5, arcos::p3dx_sh);
    for (const auto layout : {arcos::sip_layout::p2os, arcos::sip_layout::arcos, arcos::sip_layout::amrisim,
                              arcos::sip_layout::full}) {
        const auto sip = arcos::encode_sip(r, arcos::p3dx_sh, {}, layout);
        CHECK(sip.pkt.size() == 3 + 1 + arcos::sip_fixed_size(layout) + 2);
        const auto s = decode(sip.pkt);
        CHECK(s.tail_fields == static_cast<std::uint8_t>(layout));
        CHECK(s.battery == Approx(12.3));
        CHECK(s.vel == Approx(-0.4).epsilon(0.002));
        CHECK(s.rot_vel == Approx(0.5).epsilon(0.01));  // from ROTVEL, or from the wheels
        CHECK(s.rot_vel_reported == (layout != arcos::sip_layout::p2os));
    }
    CHECK(arcos::sip_fixed_size(arcos::sip_layout::p2os) == 24);
    CHECK(arcos::sip_fixed_size(arcos::sip_layout::arcos) == 31);
    CHECK(arcos::sip_fixed_size(arcos::sip_layout::amrisim) == 35);
    CHECK(arcos::sip_fixed_size(arcos::sip_layout::full) == 43);
}

TEST_CASE("encode: standing still is type 0x32, any wheel or turn is 0x33") {
    arcos::robot_report r;
    CHECK(arcos::encode_sip(r, arcos::p3dx_sh).pkt.type() == 0x32);
    r.left_vel = -0.001;
    CHECK(arcos::encode_sip(r, arcos::p3dx_sh).pkt.type() == 0x33);
    r.left_vel = 0.0002;  // rounds to 0 mm/s
    CHECK(arcos::encode_sip(r, arcos::p3dx_sh).pkt.type() == 0x32);
    r.rot_vel = 0.01;
    CHECK(arcos::encode_sip(r, arcos::p3dx_sh).pkt.type() == 0x33);
}

TEST_CASE("encode: THPOS is 4096 units a turn in -2048..2047") {
    CHECK(arcos::thpos_of(0) == 0);
    CHECK(arcos::thpos_of(std::numbers::pi / 2) == 1024);
    CHECK(arcos::thpos_of(-std::numbers::pi / 2) == -1024);
    CHECK(arcos::thpos_of(std::numbers::pi) == -2048);
    CHECK(arcos::thpos_of(std::numbers::pi - 0.001) == 2047);
    CHECK(arcos::thpos_of(2 * std::numbers::pi + 0.1) == arcos::thpos_of(0.1));
    CHECK(arcos::thpos_of(-7 * std::numbers::pi) == -2048);
    CHECK(arcos::thpos_of(std::nan("")) == 0);
}

TEST_CASE("encode: values beyond their field are clamped, not wrapped") {
    arcos::robot_report r;
    r.left_vel = 100;  // 100 m/s
    r.right_vel = -100;
    r.battery = 10000;
    r.rot_vel = -1e9;
    const auto s = decode(arcos::encode_sip(r, arcos::p3dx_sh, {}, arcos::sip_layout::arcos).pkt);
    CHECK(s.left_vel == Approx(32.767));
    CHECK(s.right_vel == Approx(-32.768));
    CHECK(s.rot_vel == Approx(-3276.8 * deg));
    CHECK(s.battery == Approx(6553.5));  // BATTERYX10 holds more than BATTERY
    r.x = 1e300;
    r.y = std::nan("");
    const auto t = decode(arcos::encode_sip(r, arcos::p3dx_sh).pkt);  // nothing undefined
    CHECK(t.ypos == 0);
}

TEST_CASE("sonar readings are split over SIPs to keep N within 200") {
    std::vector<arcos::sonar_out> sonar;
    for (int round = 0; round != 2; ++round) {
        for (std::uint8_t i = 0; i != 32; ++i) sonar.push_back({i, 0.1 * (i + 1) + round});
    }
    CHECK(arcos::max_sonar_per_sip() == 54);  // (200 - 3 - 35) / 3
    arcos::robot_report r;
    std::span<const arcos::sonar_out> left{sonar};
    std::vector<std::size_t> sent;
    arcos::robot_state s;
    while (!left.empty()) {
        const auto sip = arcos::encode_sip(r, arcos::p3dx_sh, left);
        CHECK(sip.pkt.wire()[2] <= 200);
        REQUIRE(sip.sonar_sent > 0);
        REQUIRE(arcos::decode_sip(sip.pkt.view(), arcos::p3dx_sh, s) == arcos::sip_status::ok);
        CHECK(s.sonar_count == sip.sonar_sent);
        sent.push_back(sip.sonar_sent);
        left = left.subspan(sip.sonar_sent);
    }
    CHECK(sent == std::vector<std::size_t>{54, 10});
    const auto first = arcos::encode_sip(r, arcos::p3dx_sh, sonar);
    CHECK(first.pkt.wire()[2] == 200);
    // The second SIP carried numbers 22-31 of the second round; 0-21 are from the first SIP.
    CHECK(s.sonar[31].fresh);
    CHECK(s.sonar[31].range == Approx(4.2));
    CHECK_FALSE(s.sonar[0].fresh);
    CHECK(s.sonar[0].seen);
    CHECK(s.sonar[0].range == Approx(1.1));  // the first SIP's second round

    // A tighter limit: (80 - 38) / 3 = 14 readings.
    CHECK(arcos::max_sonar_per_sip(arcos::sip_layout::amrisim, 80) == 14);
    CHECK(arcos::encode_sip(r, arcos::p3dx_sh, sonar, arcos::sip_layout::amrisim, 80).sonar_sent == 14);
    // A limit below the fixed fields gives nothing.
    CHECK(arcos::encode_sip(r, arcos::p3dx_sh, sonar, arcos::sip_layout::amrisim, 20).pkt.empty());
}

TEST_CASE("decode: sonar ranges persist, fresh marks this SIP's; numbers past 31 are counted, not stored") {
    arcos::robot_state s;
    auto a = sip_head(0, 0, 0, 0, 0);
    a.u8(3).u8(0).u16(1000).u8(5).u16(2000).u8(40).u16(3000);
    REQUIRE(arcos::decode_sip(a.finish()->view(), arcos::p2dx, s) == arcos::sip_status::ok);
    CHECK(s.sonar[0].range == Approx(0.268));  // RangeConvFactor 0.268 on a P2-DX
    CHECK(s.sonar[5].range == Approx(0.536));
    CHECK(s.sonar_ignored == 1);
    auto b = sip_head(0, 0, 0, 0, 0);
    b.u8(1).u8(5).u16(100);
    REQUIRE(arcos::decode_sip(b.finish()->view(), arcos::p2dx, s) == arcos::sip_status::ok);
    CHECK_FALSE(s.sonar[0].fresh);
    CHECK(s.sonar[0].seen);
    CHECK(s.sonar[0].range == Approx(0.268));
    CHECK(s.sonar[5].fresh);
    CHECK(s.sonar[5].range == Approx(0.0268));
    CHECK(s.sonar_ignored == 0);
    CHECK(s.tail_fields == 0);  // nothing after the sonar
}

TEST_CASE("decode: bad SIPs leave the state alone") {
    arcos::robot_state s;
    s.battery = 42;
    const auto config = arcos::packet_writer{0x20}.u8(0).finish();
    CHECK(arcos::decode_sip(config->view(), arcos::p3dx_sh, s) == arcos::sip_status::not_a_sip);
    const auto stub = arcos::packet_writer{0x32}.u16(0).u16(0).finish();
    CHECK(arcos::decode_sip(stub->view(), arcos::p3dx_sh, s) == arcos::sip_status::too_short);
    auto promised = sip_head(0, 0, 0, 0, 0);
    promised.u8(16).u8(0).u16(1000).u8(1).u16(1000);  // 16 promised, 2 sent
    CHECK(arcos::decode_sip(promised.finish()->view(), arcos::p3dx_sh, s) == arcos::sip_status::too_short);
    CHECK(s.battery == 42);
    // 0x30-0x3F are SIPs.
    auto other = sip_head(0, 0, 0, 0, 0);
    other.u8(0);
    auto bytes = of(*other.finish());
    bytes[3] = 0x3C;
    const auto sum = arcos::checksum(arcos_test::bytes(bytes.begin() + 3, bytes.end() - 2));
    bytes[bytes.size() - 2] = static_cast<std::uint8_t>(sum >> 8);
    bytes[bytes.size() - 1] = static_cast<std::uint8_t>(sum & 0xFF);
    CHECK(arcos::decode_sip(view_of(bytes), arcos::p3dx_sh, s) == arcos::sip_status::ok);
    CHECK(s.type == 0x3C);
}

namespace {

/// Field I of two robot states equal (the sonar readings member by member).
template <class T>
void check_same_field(const T& a, const T& b, std::size_t index) {
    CAPTURE(index);
    if constexpr (std::is_same_v<T, std::array<arcos::sonar_reading, arcos::max_sonar>>) {
        for (std::size_t i = 0; i != a.size(); ++i) {
            CAPTURE(i);
            CHECK(a[i].range == b[i].range);
            CHECK(a[i].fresh == b[i].fresh);
            CHECK(a[i].seen == b[i].seen);
            CHECK(a[i].raw == b[i].raw);
        }
    } else {
        CHECK(a == b);
    }
}
template <std::size_t... I>
void check_same_state(const arcos::robot_state& a, const arcos::robot_state& b, std::index_sequence<I...>) {
    (check_same_field(boost::pfr::get<I>(a), boost::pfr::get<I>(b), I), ...);
}

}  // namespace

TEST_CASE("decode: every field is rewritten: a short SIP over a full state is the short SIP over a fresh one") {
    // The full SIP: every optional field, sonar, odd bits; then one without a tail or sonar.
    arcos::robot_report r;
    r.x = 1.5;
    r.battery = 12.3;
    r.left_stall = true;
    r.front_bumpers = 3;
    r.grip_state = 0x12;
    r.digin = 0x08;
    r.charge = arcos::charge_state::bulk;
    r.fault_flags = 7;
    r.lat_vel = 0.2;
    r.temperature = -5;
    r.state_of_charge = 80;
    r.uc_time = 123456;
    r.flags3 = 0xABCD;
    arcos::set_motion(r, 0.3, 0.2, arcos::p3dx_sh);
    const std::vector<arcos::sonar_out> sonar{{3, 1.25}, {4, 0.5}, {31, 2.0}};
    const auto full = arcos::encode_sip(r, arcos::p3dx_sh, sonar, arcos::sip_layout::full);
    auto bare = sip_head(100, 200, 300, 0, 0, 110);
    bare.u8(1).u8(4).u16(700);  // one reading, no tail
    const auto short_sip = bare.finish();
    REQUIRE(short_sip);

    arcos::robot_state over;  // the full SIP first, then the short one
    REQUIRE(arcos::decode_sip(full.pkt.view(), arcos::p3dx_sh, over) == arcos::sip_status::ok);
    REQUIRE(over.tail_fields == arcos::sip_tail_count);
    REQUIRE(arcos::decode_sip(short_sip->view(), arcos::p3dx_sh, over) == arcos::sip_status::ok);

    arcos::robot_state fresh;  // the same sonar history, then the short SIP
    fresh.sonar = over.sonar;
    REQUIRE(arcos::decode_sip(short_sip->view(), arcos::p3dx_sh, fresh) == arcos::sip_status::ok);
    check_same_state(over, fresh, std::make_index_sequence<boost::pfr::tuple_size_v<arcos::robot_state>>{});
    CHECK(over.tail_fields == 0);
    CHECK(over.sonar[3].seen);
    CHECK_FALSE(over.sonar[3].fresh);  // from the full SIP: kept, not fresh
    CHECK(over.sonar[4].fresh);
    CHECK(over.sonar[4].raw == 700);
}

TEST_CASE("decode: a tail field cut short ends the tail") {
    auto w = sip_head(0, 0, 0, 0, 0, 121);
    w.u8(0).u8(0).u8(0).u8(0).u8(0).u8(0);  // no sonar; GRIP_STATE .. DIGOUT
    w.u8(0x7D);                             // half of BATTERYX10
    const auto s = decode(*w.finish());
    CHECK(s.tail_fields == 5);
    CHECK_FALSE(s.battery_x10);
    CHECK(s.battery == Approx(12.1));
}

TEST_CASE("decode: stall and bumper bits, flags, compass, XPOS bit 15") {
    // Low byte 0x07: left stall, rear bumpers 0b011; high byte 0x0B: right stall, front bumpers 0b101.
    // FLAGS 0x0421: motors, e-stop, charger power good.
    const auto s = decode(*sip_head(0x8005, 0xFFFF, 0, 0, 0, 130, 0x0B07, 0x0421, 45).u8(0).finish());
    CHECK(s.left_stall);
    CHECK(s.right_stall);
    CHECK(s.rear_bumpers == 0x03);
    CHECK(s.front_bumpers == 0x05);
    CHECK(s.motors_enabled);
    CHECK_FALSE(s.sonar_on);
    CHECK(s.estop);
    CHECK(s.charger_power_good);
    CHECK(s.has_compass);
    CHECK(s.compass / deg == Approx(90));
    CHECK(s.xpos == 5);
    CHECK(s.ypos == 0x7FFF);
    const auto only_left = decode(*sip_head(0, 0, 0, 0, 0, 130, 0x0001).u8(0).finish());
    CHECK(only_left.left_stall);
    CHECK_FALSE(only_left.right_stall);
    for (const std::uint8_t bad : {std::uint8_t{0}, std::uint8_t{181}, std::uint8_t{255}}) {
        CHECK_FALSE(decode(*sip_head(0, 0, 0, 0, 0, 130, 0, 0, bad).u8(0).finish()).has_compass);
    }
}

TEST_CASE("gripper state bits") {
    using arcos::lift_state;
    using arcos::paddle_state;
    CHECK(arcos::paddles_of(0x00) == paddle_state::none);
    CHECK(arcos::paddles_of(0x01) == paddle_state::open);
    CHECK(arcos::paddles_of(0x02) == paddle_state::closed);
    CHECK(arcos::paddles_of(0x05) == paddle_state::moving);
    CHECK(arcos::paddles_of(0x03) == paddle_state::error);
    CHECK(arcos::paddles_of(0x07) == paddle_state::moving);
    CHECK(arcos::lift_of(0x10) == lift_state::up);
    CHECK(arcos::lift_of(0x20) == lift_state::down);
    CHECK(arcos::lift_of(0x40) == lift_state::moving);
    CHECK(arcos::lift_of(0x30) == lift_state::between);
    CHECK(arcos::lift_of(0x0F) == lift_state::none);
    auto w = sip_head(0, 0, 0, 0, 0);
    w.u8(0).u8(0x12).u8(0).u8(0).u8(0xF7).u8(0);
    const auto s = decode(*w.finish());
    CHECK(s.paddles == paddle_state::closed);
    CHECK(s.lift == lift_state::up);
    CHECK((s.digin & arcos::digin_inner_beam) == 0);
    CHECK((s.digin & arcos::digin_outer_beam) != 0);
}

TEST_CASE("odometry: the counters wrap at 0x8000; the pose does not") {
    arcos::odometry o;
    CHECK_FALSE(o.started());
    auto p = o.update(32000, 100, 0, arcos::p3dx_sh);  // the first SIP: its own pose
    CHECK(p.x == Approx(32.0));
    p = o.update(32700, 100, 0, arcos::p3dx_sh);
    p = o.update(100, 100, 0, arcos::p3dx_sh);  // across 0x7FFF: +168
    CHECK(o.x_units() == 32768 + 100);
    CHECK(p.x == Approx(32.868));
    p = o.update(32700, 100, 0, arcos::p3dx_sh);  // back across 0
    CHECK(p.x == Approx(32.7));
    p = o.update(0x8000 | 32710, 100, 0, arcos::p3dx_sh);  // bit 15 is not part of the counter
    CHECK(p.x == Approx(32.71));
    o.reset();
    p = o.update(10, 20, 1024, arcos::p3dx_sh);
    CHECK(p.x == Approx(0.010));
    CHECK(p.y == Approx(0.020));
    CHECK(p.th == Approx(1024 * 0.001534));
}

TEST_CASE("odometry: whole turns of the heading are counted") {
    arcos::odometry o;
    std::int16_t th = 0;
    for (int i = 0; i != 3 * 4096 / 100; ++i) {
        o.update(0, 0, th, arcos::p3dx_sh);
        th = static_cast<std::int16_t>(th + 100);
        if (th > 2047) th = static_cast<std::int16_t>(th - 4096);
    }
    CHECK(o.total_rotation() == Approx((3 * 4096 / 100 - 1) * 100 * 0.001534));
    CHECK(std::fabs(o.current().th) <= std::numbers::pi);
}

TEST_CASE("a long drive: encoder, wire, decoder, SIP, odometry give back a continuous pose") {
    for (const arcos::robot_params* params : {&arcos::p3dx_sh, &arcos::p3dx}) {
        CAPTURE(params->subclass);
        arcos::decoder dec{arcos::client_packet_types()};
        arcos::odometry odo;
        arcos::robot_state s;
        // 1 m/s ahead for 150 s, a turn, 1.2 m/s in reverse for 200 s, then a spin on the spot.
        double x = 0.5, y = 0.25, th = 0.1;  // counters start positive (ARIA reads them unsigned)
        double max_err = 0, max_th_err = 0, max_x = 0, min_y = 0;
        int sips = 0;
        const double dt = 0.1;
        for (int step = 0; step != 4500; ++step) {
            double v = 0, w = 0;
            if (step < 1500) {
                v = 1.0;
            } else if (step < 1530) {
                w = std::numbers::pi / 2 / 3.0;
            } else if (step < 3530) {
                v = -1.2;
                w = -0.0005;
            } else {
                w = 2.5;
            }
            x += v * std::cos(th) * dt;
            y += v * std::sin(th) * dt;
            th += w * dt;
            max_x = std::max(max_x, x);
            min_y = std::min(min_y, y);

            arcos::robot_report r;
            r.x = x;
            r.y = y;
            r.th = th;
            arcos::set_motion(r, v, w, *params);
            const auto sip = arcos::encode_sip(r, *params);
            dec.feed(sip.pkt.wire(), step * dt, [&](arcos::packet_view p) {
                REQUIRE(arcos::decode_sip(p, *params, s) == arcos::sip_status::ok);
                ++sips;
                const auto pose = odo.update(s, *params);
                max_err = std::max({max_err, std::fabs(pose.x - x), std::fabs(pose.y - y)});
                max_th_err = std::max(max_th_err, std::fabs(std::remainder(pose.th - th, 2 * std::numbers::pi)));
                CHECK(std::fabs(s.vel - v) <= 0.001);
            });
        }
        CHECK(sips == 4500);
        CHECK(dec.stats() == arcos::decoder_stats{.packets = 4500});
        CHECK(max_x > 140);  // the counters wrapped several times
        CHECK(min_y < -150);
        CHECK(max_err <= params->dist_conv / 1000.0);  // within one counter unit all the way
        CHECK(max_th_err <= 0.003);
    }
}
