// pioneer-sim as ARIA sees it, byte by byte on simulated time: ARIA's
// simulated-laser setup (36, 37, 38, 35) is no request for gripper
// packets; the CONFIG packet does not make ARIA take the server for a
// simulator; OPEN as ARIA sends it (OPEN 1, one cycle after the SYNC2
// reply, CONFIG 1 after it); SIM_STAT and the SIMSTAT packet (0x62), the
// true pose over the link; the SIMSTAT decoder round-trips and refuses
// what is short or garbled.
#include <cctype>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <string>
#include <string_view>
#include <vector>

#include <doctest/doctest.h>

#include "borg/body/arcos/commands.hpp"
#include "borg/body/arcos/config_packet.hpp"
#include "borg/body/arcos/packet.hpp"
#include "borg/body/arcos/sim_stat.hpp"
#include "borg/select/random.hpp"
#include "borg/sim/server.hpp"
#include "sim_test_util.hpp"

namespace sim = borg::sim;
namespace arcos = borg::body::arcos;
using sim_test::hex;
using sim_test::of;
using sim_test::rig;
using sim_test::to_hex;

namespace {

/// Raw bytes to the server, as a client would write them.
void send_raw(rig& r, const sim_test::bytes& b) {
    r.link.client().write(b.data(), b.size());
    r.link.pump();
    r.collect();
}

bool equals_ignoring_case(std::string_view a, std::string_view b) {
    if (a.size() != b.size()) return false;
    for (std::size_t i = 0; i != a.size(); ++i) {
        if (std::tolower(static_cast<unsigned char>(a[i])) != std::tolower(static_cast<unsigned char>(b[i]))) {
            return false;
        }
    }
    return true;
}

/// A SIMSTAT-typed packet with these data bytes.
arcos::packet packet_of(std::uint8_t type, const sim_test::bytes& data) {
    auto p = arcos::packet_writer{type, arcos::max_count}.bytes({data.data(), data.size()}).finish();
    REQUIRE(p);
    return *p;
}

}  // namespace

TEST_CASE("aria parity: ARIA's simulated-laser setup asks for no gripper packets") {
    // ArSimulatedLaser::blockingConnect sends the old SRISim laser setup:
    // comInt(36, -90), comInt(37, 90), comInt(38, 50), comInt(35, 2).
    const auto start = hex("fa fb 06 24 1b 5a 00 7e 1b");
    const auto end = hex("fa fb 06 25 3b 5a 00 7f 3b");
    const auto increment = hex("fa fb 06 26 3b 32 00 58 3b");
    const auto enable = hex("fa fb 06 23 3b 02 00 25 3b");
    CHECK(of(arcos::command_packet(arcos::command{36}, -90)) == start);
    CHECK(of(arcos::command_packet(arcos::command::griprequest, 90)) == end);
    CHECK(of(arcos::command_packet(arcos::command{38}, 50)) == increment);
    CHECK(of(arcos::command_packet(arcos::command{35}, 2)) == enable);

    rig r;
    r.connect();
    const auto ignored = r.server.stats().ignored;
    for (const auto& b : {start, end, increment, enable}) send_raw(r, b);
    r.run(1.0);
    CHECK(r.sip_count() == 10);
    // No 0xE0 packet: ARIA, whose gripper is not set up at that point,
    // would log "No packet handler wanted packet with ID: 0xe0" for each.
    CHECK(r.of_type(0xE0).empty());
    CHECK(r.server.stats().ignored == ignored + 1);  // 37 90

    SUBCASE("values other than 0, 1, 2 are ignored") {
        for (const int v : {3, 90, 255, -1, -2}) {
            r.send(arcos::command_packet(arcos::command::griprequest, v));
            r.run(0.3);
        }
        CHECK(r.of_type(0xE0).empty());
        CHECK(r.server.stats().ignored == ignored + 6);
    }
    SUBCASE("ArGripper's own requests still work (2, then 0 once it knows the type)") {
        r.send(arcos::command_packet(arcos::command::griprequest, 2));
        r.run(0.3);
        const auto g = r.of_type(0xE0);
        REQUIRE(g.size() == 3);
        CHECK(g[0].data()[0] == 1);  // user I/O: ARIA logs "Gripper:  querried, using User IO."
        r.send(arcos::command_packet(arcos::command::griprequest, 0));
        r.run(0.3);
        CHECK(r.of_type(0xE0).size() == 3);
    }
}

TEST_CASE("aria parity: the CONFIG packet does not make ARIA take pioneer-sim for a simulator") {
    // ArRobotConnector::getRemoteIsSim(): the name "MobileSim" or the serial
    // "SIM" (either case) means a simulator, and then a simulated laser.
    SUBCASE("defaults") {
        rig r;
        r.connect();
        r.send(arcos::cmd::config());
        const auto c = r.of_type(arcos::config_packet_type);
        REQUIRE(c.size() == 1);
        const auto got = arcos::parse_config(c[0].view());
        REQUIRE(got);
        CHECK(got->serial == "pioneer-sim");
        CHECK_FALSE(equals_ignoring_case(got->serial, "SIM"));
        CHECK_FALSE(equals_ignoring_case(got->name, "MobileSim"));
        CHECK(got->has_gripper == 1);
    }
    SUBCASE("the serial is an option, cut at 63 characters") {
        sim::server_options so;
        const std::string long_serial(80, 'x');
        so.serial = long_serial;
        rig r{{}, {}, so};
        CHECK(r.server.options().serial == std::string(63, 'x'));
        const auto pkt = r.server.config_packet();
        const auto got = arcos::parse_config(pkt.view());
        REQUIRE(got);
        CHECK(got->serial == std::string(63, 'x'));
    }
}

TEST_CASE("aria parity: OPEN as ARIA sends it") {
    rig r;
    send_raw(r, hex("fa fb 03 00 00 00"));  // SYNC0
    send_raw(r, hex("fa fb 03 01 00 01"));  // SYNC1
    send_raw(r, hex("fa fb 03 02 00 02"));  // SYNC2
    REQUIRE(r.got.size() == 3);
    CHECK(r.server.state() == sim::server_state::ready);
    // ARIA sleeps one cycle (100 ms) after the SYNC2 reply, then sends
    // OPEN with the integer 1, then CONFIG 1 on its next cycle.
    r.run(0.1);
    CHECK(r.got.size() == 3);
    const auto open = hex("fa fb 06 01 3b 01 00 02 3b");
    CHECK(of(arcos::command_packet(arcos::command::open, 1)) == open);
    send_raw(r, open);
    CHECK(r.server.state() == sim::server_state::open);
    r.run(0.05);
    send_raw(r, hex("fa fb 06 12 3b 01 00 13 3b"));  // CONFIG 1
    REQUIRE(r.got.size() == 4);
    CHECK(r.got[3].type() == arcos::config_packet_type);
    r.run(0.05);
    REQUIRE(r.got.size() == 5);
    CHECK(r.got[4].type() == 0x32);  // the first SIP, one cycle after OPEN
    // A second OPEN 1 (ARIA's "trying to dislodge") while open changes nothing.
    send_raw(r, open);
    r.run(0.1);
    CHECK(r.sip_count() == 2);
    CHECK(r.server.stats().sessions == 1);
}

TEST_CASE("aria parity: SIM_STAT and the SIMSTAT packet") {
    rig r;
    r.connect();
    r.send(arcos::cmd::sim_set_pose(1000, -2000, 90));
    r.run(0.1);
    r.got.clear();

    SUBCASE("bare SIM_STAT: one packet, byte by byte") {
        send_raw(r, hex("fa fb 03 ed 00 ed"));
        const auto s = r.of_type(0x62);
        REQUIRE(s.size() == 1);
        CHECK(s[0].view().count() == 59);
        CHECK(to_hex(of(s[0].data())) ==
              to_hex(hex("00 00  00 00 00 00  64 00 64 00 64 00"
                         "e8 03 00 00  30 f8 ff ff  00 00 00 00  5a 00 00 00"
                         "00 00 00 00  00 00 00 00  00 00 00 00  ff ff ff ff"
                         "00 00 00 00  00 00 00 00  00 00 00 00")));
        r.run(0.5);
        CHECK(r.of_type(0x62).size() == 1);
        CHECK(r.server.stats().sim_stats == 1);
    }
    SUBCASE("SIM_STAT 1: one; 2: one before every SIP; 0: none") {
        r.send(arcos::command_packet(arcos::command::sim_stat, 1));
        CHECK(r.of_type(0x62).size() == 1);
        r.send(arcos::command_packet(arcos::command::sim_stat, 2));
        r.run(0.5);
        CHECK(r.of_type(0x62).size() == 6);
        // Each SIP comes right after a SIMSTAT.
        for (std::size_t i = 0; i != r.got.size(); ++i) {
            if (arcos::is_sip_type(r.got[i].type())) {
                REQUIRE(i > 0);
                CHECK(r.got[i - 1].type() == 0x62);
            }
        }
        r.send(arcos::command_packet(arcos::command::sim_stat, 0));
        r.run(0.5);
        CHECK(r.of_type(0x62).size() == 6);
        r.send(arcos::command_packet(arcos::command::sim_stat, 7));  // not 0, 1, 2: ignored
        r.run(0.2);
        CHECK(r.of_type(0x62).size() == 6);
        r.send(arcos::command_packet(arcos::command::sim_stat, 2));
        r.send(arcos::command_packet(arcos::command::close, 1));  // CLOSE ends them
        r.connect();
        r.run(0.5);
        CHECK(r.of_type(0x62).empty());
    }
    SUBCASE("the true pose over the link, against the odometry") {
        r.send(arcos::command_packet(arcos::command::sim_stat, 2));
        r.send(arcos::cmd::move(1000));
        r.run(8.0);
        const auto sips = r.last_sip();
        REQUIRE(r.of_type(0x62).size() >= 80);
        arcos::sim_stat s;
        const auto res = arcos::decode_sim_stat(r.of_type(0x62).back().view(), s);
        REQUIRE(res);
        // Heading 90 degrees in the world: 1 m of odometry x is 1 m of world y.
        CHECK(sips.x == doctest::Approx(1.0).epsilon(0.002));
        CHECK(s.x_mm == 1000);
        CHECK(s.y_mm == doctest::Approx(-2000 + sips.x * 1000).epsilon(0.002));
        CHECK(s.th_deg == 90);
        const auto p = s.true_pose();
        CHECK(p.x == doctest::Approx(r.bot.true_pose().x).epsilon(1e-3));
        CHECK(p.y == doctest::Approx(r.bot.true_pose().y).epsilon(1e-3));
        CHECK(p.th == doctest::Approx(std::numbers::pi / 2));
        CHECK(s.sim_interval_ms == 100);
        CHECK(s.real_interval_ms == 100);
        CHECK(s.last_interval_ms == 100);
        CHECK(s.gps_quality == -1);
        CHECK_FALSE(s.georeferenced());
    }
}

TEST_CASE("aria parity: SIMSTAT round trip") {
    arcos::sim_stat a;
    a.flags = arcos::sim_stat_flag::georeferenced | arcos::sim_stat_flag::odometry_error | 0x80000000u;
    a.sim_interval_ms = 100;
    a.real_interval_ms = 65535;
    a.last_interval_ms = 17;
    a.x_mm = -2147483647 - 1;
    a.y_mm = 2147483647;
    a.z_mm = -5;
    a.th_deg = -179;
    a.latitude = 423000000;
    a.longitude = -711000000;
    a.altitude_cm = 12345;
    a.gps_quality = 100;
    a.odometry_error_x = -1;
    a.odometry_error_y = 20000000;
    a.odometry_error_th = -30000000;
    const auto p = arcos::encode_sim_stat(a);
    CHECK(p.view().count() == 59);
    arcos::sim_stat b;
    REQUIRE(arcos::decode_sim_stat(p.view(), b));
    CHECK(b.flags == a.flags);
    CHECK(b.sim_interval_ms == a.sim_interval_ms);
    CHECK(b.real_interval_ms == a.real_interval_ms);
    CHECK(b.last_interval_ms == a.last_interval_ms);
    CHECK(b.x_mm == a.x_mm);
    CHECK(b.y_mm == a.y_mm);
    CHECK(b.z_mm == a.z_mm);
    CHECK(b.th_deg == a.th_deg);
    CHECK(b.has_gps);
    CHECK(b.latitude == a.latitude);
    CHECK(b.longitude == a.longitude);
    CHECK(b.altitude_cm == a.altitude_cm);
    CHECK(b.gps_quality == a.gps_quality);
    CHECK(b.has_odometry_error);
    CHECK(b.odometry_error_x == a.odometry_error_x);
    CHECK(b.odometry_error_y == a.odometry_error_y);
    CHECK(b.odometry_error_th == a.odometry_error_th);
    CHECK(b.true_pose().th == doctest::Approx(-179 * std::numbers::pi / 180));

    // Later fields after the odometry block are allowed (and not read).
    auto data = of(p.data());
    data.push_back(0x42);
    arcos::sim_stat c;
    CHECK(arcos::decode_sim_stat(packet_of(0x62, data).view(), c));
    CHECK(c.y_mm == a.y_mm);

    // 180 and -180 degrees are the same heading: pi.
    arcos::sim_stat h;
    h.th_deg = -180;
    CHECK(h.true_pose().th == doctest::Approx(std::numbers::pi));
    h.th_deg = 540;
    CHECK(h.true_pose().th == doctest::Approx(std::numbers::pi));
}

TEST_CASE("aria parity: a SIMSTAT as AMRISim sent it") {
    // AMRISim's p3dx-sh after driving about 1 m, odometry error simulated (flags bit 2).
    const auto data = hex("00 00 04 00 00 00 64 00 64 00 69 00 2a 04 00 00 00 00 00 00 00 00 00 00"
                          "00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 ff ff ff ff"
                          "be 3e 1c 02 18 0a a3 01 f4 72 00 00");
    arcos::sim_stat s;
    REQUIRE(arcos::decode_sim_stat(packet_of(0x62, data).view(), s));
    CHECK(s.flags == arcos::sim_stat_flag::odometry_error);
    CHECK(s.sim_interval_ms == 100);
    CHECK(s.real_interval_ms == 100);
    CHECK(s.last_interval_ms == 105);
    CHECK(s.x_mm == 1066);
    CHECK(s.y_mm == 0);
    CHECK(s.th_deg == 0);
    CHECK_FALSE(s.georeferenced());
    CHECK(s.gps_quality == -1);
    CHECK(s.has_odometry_error);
    CHECK(s.odometry_error_x == 0x021c3ebe);
    CHECK(s.odometry_error_y == 0x01a30a18);
    CHECK(s.odometry_error_th == 0x72f4);
    // pioneer-sim's packet has the same size and layout.
    CHECK(arcos::encode_sim_stat(s).view().data().size() == data.size());
    CHECK(of(arcos::encode_sim_stat(s).view().data()) == data);
}

TEST_CASE("aria parity: a malformed SIMSTAT is refused") {
    arcos::sim_stat good;
    good.x_mm = 1234;
    const auto full = of(arcos::encode_sim_stat(good).data());
    REQUIRE(full.size() == 56);
    arcos::sim_stat untouched;
    untouched.x_mm = 777;

    const auto refused = [&](const arcos::packet& p, arcos::sim_stat_status st, std::size_t at) {
        arcos::sim_stat s = untouched;
        const auto r = arcos::decode_sim_stat(p.view(), s);
        CHECK_FALSE(r);
        CHECK(r.status == st);
        CHECK(r.at == at);
        CHECK(s.x_mm == 777);
        CHECK_FALSE(arcos::to_string(r.status).empty());
    };

    SUBCASE("another packet type") { refused(packet_of(0x32, full), arcos::sim_stat_status::not_sim_stat, 0); }
    SUBCASE("every cut short of a whole block") {
        for (std::size_t n = 0; n != full.size(); ++n) {
            CAPTURE(n);
            const sim_test::bytes cut(full.begin(), full.begin() + static_cast<std::ptrdiff_t>(n));
            arcos::sim_stat s = untouched;
            const auto r = arcos::decode_sim_stat(packet_of(0x62, cut).view(), s);
            if (n == 28 || n == 44) {
                CHECK(r);  // the pose alone, or the pose and the GPS block
                CHECK(s.x_mm == 1234);
                CHECK(s.has_gps == (n == 44));
                CHECK_FALSE(s.has_odometry_error);
            } else if (n < 28) {
                refused(packet_of(0x62, cut), arcos::sim_stat_status::too_short, n);
            } else if (n < 44) {
                refused(packet_of(0x62, cut), arcos::sim_stat_status::gps_block_truncated, n);
            } else {
                refused(packet_of(0x62, cut), arcos::sim_stat_status::odometry_block_truncated, n);
            }
        }
    }
    SUBCASE("reserved bytes not 0 (an older layout with strings)") {
        auto d = full;
        d[0] = 'x';
        refused(packet_of(0x62, d), arcos::sim_stat_status::reserved_not_zero, 0);
        d[0] = 0;
        d[1] = 'y';
        refused(packet_of(0x62, d), arcos::sim_stat_status::reserved_not_zero, 1);
    }
    SUBCASE("flags that promise a block the packet lacks") {
        auto d = full;
        d[2] = static_cast<std::uint8_t>(arcos::sim_stat_flag::georeferenced);
        d.resize(28);
        refused(packet_of(0x62, d), arcos::sim_stat_status::gps_block_missing, 28);
        d = full;
        d[2] = static_cast<std::uint8_t>(arcos::sim_stat_flag::odometry_error);
        d.resize(44);
        refused(packet_of(0x62, d), arcos::sim_stat_status::odometry_block_missing, 44);
    }
    SUBCASE("garbage of every length is read within bounds") {
        borg::select::splitmix64 g{2024};
        int accepted = 0;
        for (int i = 0; i != 2000; ++i) {
            const std::size_t n = static_cast<std::size_t>(g.next() % 80);
            sim_test::bytes d(n);
            for (auto& b : d) b = static_cast<std::uint8_t>(g.next());
            if (i % 2 == 0 && n >= 2) d[0] = d[1] = 0;  // past the reserved-byte check half the time
            arcos::sim_stat s;
            const auto r = arcos::decode_sim_stat(packet_of(0x62, d).view(), s);
            if (r) ++accepted;
            CHECK(r.at <= n);
        }
        CHECK(accepted > 0);
    }
}
