// The connection against the simulated Pioneer over the in-process link,
// on simulated time: the handshake, a robot left open, peers that answer
// wrongly or not at all, unknown robots, SIPs into the state, the loss of
// SIPs, the goodbye.
#include <cmath>
#include <cstdint>
#include <deque>
#include <string>
#include <string_view>
#include <vector>

#include <doctest/doctest.h>

#include "borg/body/arcos/identity.hpp"
#include "borg/body/pioneer_connection.hpp"
#include "client_test_util.hpp"

using namespace client_test;

namespace {

/// Steps the rig for dt, updating the connection every 10 ms.
void run(sim_rig& r, double dt) {
    const int n = static_cast<int>(dt / 0.01 + 0.5);
    for (int i = 0; i != n; ++i) {
        r.step(0.01);
        r.conn.update();
    }
}

/// A peer that answers the handshake as told: replies[k] is what it sends
/// for the k-th SYNC-numbered packet it gets (empty: nothing).
struct scripted_peer {
    arcos::decoder in{arcos::type_set::all()};
    std::deque<std::uint8_t> out;
    std::vector<std::uint8_t> commands;  // every command number received
    std::vector<std::vector<std::uint8_t>> replies;
    std::size_t next = 0;

    std::size_t write(const std::uint8_t* data, std::size_t n) {
        in.feed(arcos::byte_span{data, n}, 0.0, [this](arcos::packet_view p) {
            commands.push_back(p.type());
            if (p.type() > 2) return;
            if (next < replies.size()) {
                for (const auto b : replies[next]) out.push_back(b);
            }
            ++next;
        });
        return n;
    }
    std::size_t read(std::uint8_t* buf, std::size_t n) {
        std::size_t k = 0;
        while (k < n && !out.empty()) {
            buf[k++] = out.front();
            out.pop_front();
        }
        return k;
    }
    static std::vector<std::uint8_t> bytes(const arcos::packet& p) { return {p.wire().begin(), p.wire().end()}; }
};

/// A peer that takes everything and never says a word.
struct silent_peer {
    std::size_t written = 0;
    std::size_t write(const std::uint8_t*, std::size_t n) {
        written += n;
        return n;
    }
    std::size_t read(std::uint8_t*, std::size_t) { return 0; }
};

/// The handshake on simulated time: c reads t, each poll lets 10 ms pass.
template <class Peer>
bool connect_on_sim_time(body::pioneer_connection<body::in_process_link<Peer>, body::manual_clock>& c, double& t) {
    return c.connect([&] { t += 0.01; });
}

}  // namespace

TEST_CASE("connection: the handshake with the simulated Pioneer, then SIPs") {
    sim_rig r;
    REQUIRE(r.connect());
    CHECK(r.conn.status() == body::link_status::connected);
    CHECK(r.conn.error().empty());
    CHECK(r.conn.robot_name() == "pioneer-sim");
    CHECK(r.conn.robot_class() == "Pioneer");
    CHECK(r.conn.robot_subclass() == "p3dx-sh");
    CHECK(r.conn.params() == &arcos::p3dx_sh);
    REQUIRE(r.conn.config().has_value());
    CHECK(r.conn.config()->sip_cycle == 100);
    CHECK(std::string{r.conn.message()} == "connected to in-process simulator: pioneer-sim (Pioneer p3dx-sh)");
    CHECK(r.server.is_open());

    // The handshake as the robot saw it: SYNC0, SYNC1, SYNC2, OPEN, CONFIG.
    REQUIRE(r.log.all.size() >= 5);
    CHECK(r.log.all[0].number == 0);
    CHECK(r.log.all[0].state == sim::server_state::sync0);
    CHECK(r.log.all[1].number == 1);
    CHECK(r.log.all[2].number == 2);
    CHECK(r.log.all[3].number == 1);
    CHECK(r.log.all[3].state == sim::server_state::ready);
    CHECK(r.log.all[3].has_int);  // OPEN 1, as ARIA sends it: a bare OPEN is the bytes of SYNC1
    CHECK(r.log.all[3].value == 1);
    CHECK(r.log.all[3].at - r.log.all[2].at == doctest::Approx(0.1).epsilon(0.15));  // one cycle after SYNC2
    CHECK(r.log.all[4].number == static_cast<std::uint8_t>(arcos::command::config));
    CHECK(r.log.count(arcos::command::enable) == 0);  // not asked for

    const auto before = r.conn.state().sips;
    run(r, 1.0);
    CHECK(r.conn.state().sips - before >= 9);
    CHECK(r.conn.state().sips - before <= 11);
    CHECK(r.conn.state().connected);
    CHECK(r.conn.state().sip.battery == doctest::Approx(13.0).epsilon(0.01));
    CHECK_FALSE(r.conn.state().sip.motors_enabled);
    CHECK(r.conn.state().params == &arcos::p3dx_sh);
}

TEST_CASE("connection: ENABLE on request; driving shows in the decoded pose") {
    sim_rig r{{.enable_motors = true}};
    REQUIRE(r.connect());
    run(r, 0.2);
    CHECK(r.log.count(arcos::command::enable) == 1);
    CHECK(r.bot.motors_enabled());
    CHECK(r.conn.state().sip.motors_enabled);

    r.conn.send(arcos::cmd::vel(400));
    for (int i = 0; i != 20; ++i) {  // 2 s, with a PULSE every 0.5 s for the watchdog
        run(r, 0.1);
        if (i % 5 == 4) r.conn.send(arcos::cmd::pulse());
    }
    const auto& s = r.conn.state();
    CHECK(s.pose.x > 0.5);
    CHECK(s.pose.x == doctest::Approx(r.bot.odometry().x).epsilon(0.05));
    CHECK(std::fabs(s.pose.y) < 0.01);
    CHECK(s.sip.vel == doctest::Approx(0.4).epsilon(0.05));
}

TEST_CASE("connection: a robot left open by an earlier client is closed and connected again") {
    sim_rig r;
    REQUIRE(r.connect());
    run(r, 0.5);  // SIPs flow; this client now vanishes without CLOSE
    REQUIRE(r.server.is_open());

    // A second client on the same link finds SIPs where it expects the SYNC0 echo.
    connection second{link_transport{r.gate}, body::manual_clock{&r.t}};
    const bool ok = second.connect([&] { r.step(); });
    CHECK(ok);
    CHECK(second.stats().left_open_closes >= 1);
    CHECK(r.log.count(arcos::command::close) >= 1);
    CHECK(second.status() == body::link_status::connected);
    CHECK(r.server.is_open());
}

TEST_CASE("connection: a peer that never answers gives up after 5 tries of SYNC0") {
    silent_peer peer;
    double t = 0;
    body::pioneer_connection c{body::in_process_link{peer, "silent peer"}, body::manual_clock{&t}};
    CHECK_FALSE(connect_on_sim_time(c, t));
    CHECK(c.status() == body::link_status::failed);
    CHECK(std::string{c.error()} == "cannot connect to silent peer: no answer to SYNC0 after 5 tries");
    CHECK(c.stats().sent_of(arcos::command::sync0) == 5);
    CHECK(c.stats().sent_of(arcos::command::sync1) == 0);
    CHECK(t == doctest::Approx(5.0).epsilon(0.01));  // 5 x 1 s
}

TEST_CASE("connection: the whole handshake is bounded by connect_timeout") {
    silent_peer peer;
    double t = 0;
    body::pioneer_connection c{body::in_process_link{peer, "silent peer"}, body::manual_clock{&t},
                               {.sync_timeout = 1.0, .max_tries = 100, .connect_timeout = 3.0}};
    CHECK_FALSE(connect_on_sim_time(c, t));
    CHECK(std::string{c.error()} == "cannot connect to silent peer: the handshake did not finish within 3.0 s");
    CHECK(t == doctest::Approx(3.0).epsilon(0.01));
}

TEST_CASE("connection: a wrong reply starts the handshake again from SYNC0") {
    scripted_peer peer;
    const auto e0 = scripted_peer::bytes(arcos::sync_echo(0));
    const auto e1 = scripted_peer::bytes(arcos::sync_echo(1));
    const auto e2 = scripted_peer::bytes(arcos::sync_echo(2));  // an echo of SYNC2 where SYNC1's was due
    const auto who = scripted_peer::bytes(*arcos::encode_sync2_reply("robbie", "p3dx-sh"));
    peer.replies = {e0, e2, e0, e1, who};
    double t = 0;
    body::pioneer_connection c{body::in_process_link{peer, "scripted"}, body::manual_clock{&t}, {.request_config = false}};
    REQUIRE(connect_on_sim_time(c, t));
    CHECK(c.stats().restarts == 1);
    CHECK(c.robot_name() == "robbie");
    // SYNC0 SYNC1 (wrong reply) SYNC0 SYNC1 SYNC2 OPEN
    CHECK(peer.commands == std::vector<std::uint8_t>{0, 1, 0, 1, 2, 1});
    CHECK(t < 0.2);  // no timeout was needed: only open_delay (0.1 s) before OPEN
}

TEST_CASE("connection: the subclass picks the parameters; an unknown one is refused") {
    SUBCASE("the older P3-DX: other units") {
        scripted_peer peer;
        peer.replies = {scripted_peer::bytes(arcos::sync_echo(0)), scripted_peer::bytes(arcos::sync_echo(1)),
                        scripted_peer::bytes(*arcos::encode_sync2_reply("old", "P3DX"))};
        double t = 0;
        body::pioneer_connection c{body::in_process_link{peer, "scripted"}, body::manual_clock{&t}, {.request_config = false}};
        REQUIRE(connect_on_sim_time(c, t));
        CHECK(c.robot_subclass() == "p3dx");  // lower-cased, as ARIA does
        CHECK(c.params() == &arcos::p3dx);
    }
    SUBCASE("unknown: refused") {
        scripted_peer peer;
        peer.replies = {scripted_peer::bytes(arcos::sync_echo(0)), scripted_peer::bytes(arcos::sync_echo(1)),
                        scripted_peer::bytes(*arcos::encode_sync2_reply("artoo", "r2d2"))};
        double t = 0;
        body::pioneer_connection c{body::in_process_link{peer, "scripted"}, body::manual_clock{&t}, {.request_config = false}};
        CHECK_FALSE(connect_on_sim_time(c, t));
        CHECK(std::string{c.error()} ==
              "cannot connect to scripted: no parameters for robot subclass 'r2d2' (robot 'artoo', class 'Pioneer')");
        CHECK(peer.commands == std::vector<std::uint8_t>{0, 1, 2});  // no OPEN
    }
    SUBCASE("unknown, with fallback parameters: accepted") {
        scripted_peer peer;
        peer.replies = {scripted_peer::bytes(arcos::sync_echo(0)), scripted_peer::bytes(arcos::sync_echo(1)),
                        scripted_peer::bytes(*arcos::encode_sync2_reply("artoo", "r2d2"))};
        double t = 0;
        body::pioneer_connection c{body::in_process_link{peer, "scripted"}, body::manual_clock{&t},
                                   {.request_config = false, .fallback_params = &arcos::p3dx_sh}};
        CHECK(connect_on_sim_time(c, t));
        CHECK(c.params() == &arcos::p3dx_sh);
    }
}

TEST_CASE("connection: no CONFIG reply: connected after config_timeout all the same") {
    scripted_peer peer;
    peer.replies = {scripted_peer::bytes(arcos::sync_echo(0)), scripted_peer::bytes(arcos::sync_echo(1)),
                    scripted_peer::bytes(*arcos::encode_sync2_reply("quiet", "p3dx-sh"))};
    double t = 0;
    body::pioneer_connection c{body::in_process_link{peer, "scripted"}, body::manual_clock{&t}};
    REQUIRE(connect_on_sim_time(c, t));
    CHECK_FALSE(c.config().has_value());
    CHECK(t == doctest::Approx(1.1).epsilon(0.02));  // open_delay, then config_timeout
    const auto configs = c.stats().sent_of(arcos::command::config);
    CHECK(configs >= 4);  // every 0.2 s for 1 s
    CHECK(configs <= 6);
}

TEST_CASE("connection: SIPs stop: reported, and the motors are told to stop") {
    sim_rig r{{.enable_motors = true}};
    REQUIRE(r.connect());
    r.conn.send(arcos::cmd::vel(300));
    run(r, 1.0);
    r.conn.send(arcos::cmd::pulse());
    REQUIRE(r.bot.velocity() > 0.25);

    const std::size_t mark = r.log.all.size();
    r.gate.mute = true;  // the robot's bytes no longer arrive
    const double lost_at = r.t;
    for (int i = 0; i != 300 && r.conn.status() == body::link_status::connected; ++i) {
        r.step(0.01);
        r.conn.update();
    }
    REQUIRE(r.conn.status() == body::link_status::sip_lost);
    CHECK(r.t - lost_at == doctest::Approx(2.0).epsilon(0.1));
    CHECK_FALSE(r.conn.state().connected);
    CHECK(std::string{r.conn.message()}.rfind("no SIP from in-process simulator for 2.0 s: STOP, VEL 0 and RVEL 0 sent",
                                              0) == 0);
    CHECK(r.conn.stats().sip_losses == 1);
    run(r, 0.05);  // the commands reach the robot
    CHECK(r.log.count(arcos::command::stop, mark) == 1);
    REQUIRE(r.log.count(arcos::command::vel, mark) == 1);
    CHECK(r.log.of(arcos::command::vel, mark)[0].value == 0);
    REQUIRE(r.log.count(arcos::command::rvel, mark) == 1);
    CHECK(r.log.of(arcos::command::rvel, mark)[0].value == 0);
    run(r, 1.5);
    CHECK(r.bot.velocity() == doctest::Approx(0.0));

    r.gate.mute = false;  // SIPs again
    run(r, 0.3);
    CHECK(r.conn.status() == body::link_status::connected);
    CHECK(std::string{r.conn.message()}.rfind("SIPs from in-process simulator again", 0) == 0);
}

TEST_CASE("connection: disconnect sends ENABLE 0, then CLOSE") {
    sim_rig r{{.enable_motors = true}};
    REQUIRE(r.connect());
    run(r, 0.3);
    const std::size_t mark = r.log.all.size();
    r.conn.disconnect();
    r.link.pump();
    REQUIRE(r.log.all.size() == mark + 2);
    CHECK(r.log.all[mark].number == static_cast<std::uint8_t>(arcos::command::enable));
    CHECK(r.log.all[mark].value == 0);
    CHECK(r.log.all[mark + 1].number == static_cast<std::uint8_t>(arcos::command::close));
    CHECK(r.server.state() == sim::server_state::sync0);
    CHECK_FALSE(r.bot.motors_enabled());
    CHECK(r.conn.status() == body::link_status::closed);
    CHECK_FALSE(r.conn.transport().is_open());
    CHECK_FALSE(r.conn.send(arcos::cmd::pulse()));
}
