// The reconnect policy (connection_options::reconnect): a robot that
// reboots under a live link (its SIPs stop, it waits for a fresh
// handshake), in-process on simulated time; and a pioneer-sim TCP server
// that goes away and comes back on the same port, in real time. Without
// the policy the link stays lost.
#include <atomic>
#include <chrono>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include <doctest/doctest.h>

#include "behaviors.hpp"
#include "borg/body/body_controller.hpp"
#include "borg/body/pioneer_connection.hpp"
#include "borg/body/tcp_client.hpp"
#include "borg/memory.hpp"
#include "borg/sim/robot.hpp"
#include "borg/sim/server.hpp"
#include "borg/sim/tcp_server.hpp"
#include "borg/sim/world.hpp"
#include "client_test_util.hpp"

using namespace client_test;

namespace {

/// The statuses the connection went through, each once per change.
struct status_trail {
    std::vector<body::link_status> seen;
    void note(body::link_status s) {
        if (seen.empty() || seen.back() != s) seen.push_back(s);
    }
};

body::connection_options reconnecting(double lost_timeout = 1.0) {
    body::connection_options o{.enable_motors = true};
    o.reconnect = {.enabled = true, .first_delay = 0.1, .max_delay = 0.5, .lost_timeout = lost_timeout};
    return o;
}

}  // namespace

TEST_CASE("reconnect: a robot that reboots under the link is handshaken again, robot.connected false meanwhile") {
    sim_rig r{reconnecting(1.0)};
    REQUIRE(r.connect());
    body::body_controller b{r.conn};
    borg::memory<bc::memory_schema> m;
    status_trail trail;
    auto run = [&](double dt) {
        for (int i = 0; i != static_cast<int>(dt / 0.01 + 0.5); ++i) {
            r.step(0.01);
            b.update(m);
            trail.note(r.conn.status());
        }
    };
    run(0.5);
    REQUIRE(r.conn.connected());
    const auto sessions_before = r.server.stats().sessions;

    r.server.disconnect();  // the robot reboots: no more SIPs, its ARCOS waits for SYNC0
    const double down_at = r.t;
    bool saw_disconnected_in_memory = false;
    for (int i = 0; i != 1000 && !(r.conn.connected() && r.conn.stats().reconnects == 1); ++i) {
        run(0.01);
        m.set_now(r.t);
        if (r.conn.status() != body::link_status::connected &&
            m.holds(borg::isnow(bc::mem::robot_connected == false)))
            saw_disconnected_in_memory = true;
    }
    REQUIRE(r.conn.connected());
    CHECK(r.conn.stats().reconnects == 1);
    CHECK(r.conn.stats().sip_losses == 1);
    CHECK(r.server.stats().sessions == sessions_before + 1);
    CHECK(saw_disconnected_in_memory);
    // Lost after sip_timeout (2 s), dropped after lost_timeout (1 s) more,
    // reopened after first_delay (0.1 s), then the handshake.
    CHECK(r.t - down_at == doctest::Approx(3.2).epsilon(0.05));
    CHECK(trail.seen == std::vector<body::link_status>{body::link_status::connected, body::link_status::sip_lost,
                                                       body::link_status::reconnecting, body::link_status::connecting,
                                                       body::link_status::connected});
    CHECK(std::string{r.conn.message()}.rfind("connected to in-process simulator again after 1 attempt", 0) == 0);
    run(0.5);
    m.set_now(r.t);
    CHECK(m.holds(borg::isnow(bc::mem::robot_connected == true)));
    CHECK(r.conn.state().sips >= 4);
}

TEST_CASE("reconnect: off by default: a rebooted robot stays lost") {
    sim_rig r{{.enable_motors = true}};
    REQUIRE(r.connect());
    for (int i = 0; i != 50; ++i) {
        r.step(0.01);
        r.conn.update();
    }
    r.server.disconnect();
    for (int i = 0; i != 1000; ++i) {
        r.step(0.01);
        r.conn.update();
    }
    CHECK(r.conn.status() == body::link_status::sip_lost);
    CHECK(r.conn.stats().reconnect_attempts == 0);
    CHECK(r.server.state() != sim::server_state::open);
}

TEST_CASE("reconnect: a link that cannot be opened again says so and keeps waiting") {
    sim_rig r{reconnecting(0.5)};
    REQUIRE(r.connect());
    for (int i = 0; i != 50; ++i) {
        r.step(0.01);
        r.conn.update();
    }
    r.conn.transport().close();  // the in-process link cannot be reopened
    for (int i = 0; i != 300; ++i) {
        r.step(0.01);
        r.conn.update();
    }
    CHECK(r.conn.status() == body::link_status::reconnecting);
    CHECK(r.conn.stats().reconnect_attempts >= 5);  // every 0.5 s at most, after 0.1, 0.2, 0.4
    CHECK(std::string{r.conn.message()}.find("this transport cannot be opened again") != std::string::npos);
    CHECK_FALSE(r.conn.state().connected);
}

namespace {

/// pioneer-sim's server on 127.0.0.1:port in a thread, until destroyed.
struct tcp_sim {
    sim::world world{};
    sim::robot bot{world};
    sim::arcos_server server{bot};
    sim::tcp_server tcp;
    std::atomic<bool> stop{false};
    std::thread thread;

    explicit tcp_sim(std::uint16_t port) : tcp{server, {.bind = "127.0.0.1", .port = port}} {
        std::string err;
        REQUIRE_MESSAGE(tcp.start(err), err);
        thread = std::thread([this] { tcp.run(stop); });
    }
    ~tcp_sim() {
        stop = true;
        thread.join();
    }
};

}  // namespace

TEST_CASE("reconnect over TCP: the server goes away and comes back on the same port; the client is back within 1 s") {
    std::optional<tcp_sim> server{std::in_place, std::uint16_t{0}};
    const std::uint16_t port = server->tcp.port();
    auto link = body::tcp_client::connect("127.0.0.1", port, 2.0);
    REQUIRE_MESSAGE(link.ok(), std::string{link.error()});
    body::pioneer_connection robot{std::move(*link), reconnecting()};
    REQUIRE_MESSAGE(robot.connect(), std::string{robot.error()});
    status_trail trail;
    auto run_while = [&](auto&& cond, double limit) {
        const double end = robot.now() + limit;
        while (cond() && robot.now() < end) {
            robot.update();
            trail.note(robot.status());
            std::this_thread::sleep_for(std::chrono::milliseconds(5));
        }
    };
    run_while([] { return true; }, 0.3);
    REQUIRE(robot.connected());

    server.reset();  // the robot's server is gone: the link closes
    run_while([&] { return robot.status() != body::link_status::reconnecting; }, 3.0);
    REQUIRE(robot.status() == body::link_status::reconnecting);
    run_while([] { return true; }, 1.0);  // refused attempts, backing off
    CHECK(robot.status() == body::link_status::reconnecting);
    CHECK(robot.stats().reconnect_attempts >= 2);

    server.emplace(port);  // back, listening on the same port
    const double listening_at = robot.now();
    run_while([&] { return !robot.connected(); }, 5.0);
    REQUIRE(robot.connected());
    const double back_after = robot.now() - listening_at;
    MESSAGE("connected again " << back_after << " s after the server listened again, after "
                               << robot.stats().reconnect_attempts << " attempts");
    CHECK(back_after < 1.0);
    CHECK(robot.stats().reconnects == 1);
    run_while([] { return true; }, 0.3);
    CHECK(robot.connected());
    CHECK(robot.state().sips >= 2);
    CHECK(trail.seen.front() == body::link_status::connected);
    CHECK(trail.seen.back() == body::link_status::connected);
    robot.disconnect();
}
