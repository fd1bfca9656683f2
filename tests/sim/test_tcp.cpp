// The TCP server on loopback, in real time: a plain POSIX socket client
// does the handshake, gets SIPs, drives, is refused as a second client,
// disconnects, connects again, and sends CLOSE. Every wait has a timeout,
// so a broken server fails the test instead of hanging it.
#include <chrono>
#include <string>
#include <thread>

#include <doctest/doctest.h>

#include "borg/body/arcos/commands.hpp"
#include "borg/body/arcos/sip.hpp"
#include "borg/sim/robot.hpp"
#include "borg/sim/server.hpp"
#include "borg/sim/tcp_server.hpp"
#include "borg/sim/world.hpp"
#include "tcp_test_util.hpp"

using namespace tcp_test;

TEST_CASE("tcp: handshake, SIPs, driving, reconnecting, CLOSE over loopback") {
    static served s;  // large: not on the stack
    REQUIRE(s.start());
    const std::uint16_t port = s.tcp.port();
    REQUIRE(port != 0);

    tcp_client c;
    REQUIRE(c.connect(port));
    REQUIRE(handshake(c));

    // SIPs, every 100 ms.
    const auto t0 = clock_type::now();
    int sips = 0;
    arcos::robot_state state;
    while (since(t0) < 0.55) {
        if (const auto p = c.wait_sip(1.0)) {
            ++sips;
            CHECK(arcos::decode_sip(p->view(), arcos::p3dx_sh, state) == arcos::sip_status::ok);
        } else {
            break;
        }
    }
    CHECK(sips >= 3);   // about 5 in 0.55 s; a loaded machine may bunch them
    CHECK(sips <= 10);
    CHECK_FALSE(state.motors_enabled);

    // Drive: ENABLE 1, VEL 300, resent like ARIA does.
    REQUIRE(c.send(arcos::cmd::enable(true)));
    REQUIRE(c.send(arcos::cmd::vel(300)));
    bool saw_moving = false;
    const auto t1 = clock_type::now();
    while (since(t1) < 1.5) {
        const auto p = c.wait_sip(1.0);
        if (!p) break;
        saw_moving = saw_moving || p->type() == 0x33;
        CHECK(arcos::decode_sip(p->view(), arcos::p3dx_sh, state) == arcos::sip_status::ok);
        c.send(arcos::cmd::vel(300));
    }
    CHECK(saw_moving);
    CHECK(state.motors_enabled);
    CHECK(state.xpos > 100);  // mm: at least 1 s at up to 300 mm/s
    CHECK(state.vel > 0.2);

    // A second client is turned away while the first is connected.
    {
        tcp_client other;
        REQUIRE(other.connect(port));
        CHECK(other.wait_hang_up(2.0));
    }

    // The first hangs up; the next one gets a fresh session.
    c.close();
    tcp_client d;
    bool again = false;
    for (int attempt = 0; attempt != 5 && !again; ++attempt) {
        again = d.connect(port) && handshake(d);
        if (!again) std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
    REQUIRE(again);
    const auto p = d.wait_sip(1.5);
    REQUIRE(p);
    arcos::robot_state fresh;
    REQUIRE(arcos::decode_sip(p->view(), arcos::p3dx_sh, fresh) == arcos::sip_status::ok);
    CHECK_FALSE(fresh.motors_enabled);  // disabled again
    CHECK(fresh.xpos < 20);             // odometry restarted at OPEN
    CHECK(fresh.type == 0x32);

    // CLOSE: the stream stops and the server hangs up.
    REQUIRE(d.send(arcos::command_packet(arcos::command::close, 1)));
    CHECK(d.wait_hang_up(2.0));

    s.stop = true;
    s.thread.join();
    CHECK(s.logged("client connected from 127.0.0.1:"));
    CHECK(s.logged("handshake done"));
    CHECK(s.logged("session open"));
    CHECK(s.logged("refused"));
    CHECK(s.logged("client disconnected"));
    CHECK(s.logged("client sent CLOSE"));
    CHECK(s.tcp.clients() >= 2);
}

TEST_CASE("tcp: a port in use is refused with a message") {
    sim::world w;
    sim::robot bot{w};
    sim::arcos_server a{bot};
    sim::arcos_server b{bot};
    sim::tcp_server first{a, {"127.0.0.1", 0, false}};
    std::string error;
    REQUIRE(first.start(error));
    sim::tcp_server second{b, {"127.0.0.1", first.port(), false}};
    CHECK_FALSE(second.start(error));
    CHECK(error.find("cannot bind") != std::string::npos);
    sim::tcp_server bad{b, {"not-an-address", 0, false}};
    CHECK_FALSE(bad.start(error));
    CHECK(error.find("not-an-address") != std::string::npos);
}
