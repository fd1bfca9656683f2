// The in-process link: the byte queues (bounds, wrap-around, one writer
// and one reader on two threads), and a client that knows nothing but
// write() and read() driving the robot through it.
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <thread>
#include <vector>

#include <doctest/doctest.h>

#include "borg/body/arcos/commands.hpp"
#include "borg/body/arcos/decoder.hpp"
#include "borg/body/arcos/identity.hpp"
#include "borg/body/arcos/odometry.hpp"
#include "borg/body/arcos/sip.hpp"
#include "borg/sim/link.hpp"
#include "sim_test_util.hpp"

#if __has_include("borg/body/transport.hpp")
#include "borg/body/transport.hpp"
// The client's end of the link is a client transport.
static_assert(borg::body::transport<borg::sim::link_endpoint<8192>>);
#endif

namespace sim = borg::sim;
namespace arcos = borg::body::arcos;

TEST_CASE("link: a byte queue keeps order and its bound") {
    sim::byte_queue<8> q;
    const std::uint8_t in[] = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10};
    std::uint8_t out[16]{};
    CHECK(q.empty());
    CHECK(q.write(in, 5) == 5);
    CHECK(q.size() == 5);
    CHECK(q.read(out, 3) == 3);
    CHECK(out[0] == 1);
    CHECK(out[2] == 3);
    // 2 left; room for 6 more, across the end of the ring.
    CHECK(q.write(in + 5, 5) == 5);
    CHECK(q.write(in, 4) == 1);
    CHECK(q.space() == 0);
    CHECK(q.read(out, 16) == 8);
    const std::uint8_t expect[] = {4, 5, 6, 7, 8, 9, 10, 1};
    for (int i = 0; i != 8; ++i) CHECK(out[i] == expect[i]);
    CHECK(q.read(out, 16) == 0);
}

TEST_CASE("link: one writer thread, one reader thread") {
    static sim::byte_queue<64> q;
    constexpr std::size_t total = 200000;
    std::atomic<bool> ok{true};
    std::thread writer([&] {
        std::size_t sent = 0;
        const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
        while (sent < total && std::chrono::steady_clock::now() < deadline) {
            std::uint8_t chunk[7];
            const std::size_t n = total - sent < 7 ? total - sent : 7;
            for (std::size_t i = 0; i != n; ++i) chunk[i] = static_cast<std::uint8_t>((sent + i) * 31);
            sent += q.write(chunk, n);
        }
        if (sent != total) ok = false;
    });
    std::size_t got = 0;
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
    while (got < total && std::chrono::steady_clock::now() < deadline) {
        std::uint8_t buf[13];
        const std::size_t n = q.read(buf, sizeof buf);
        for (std::size_t i = 0; i != n; ++i) {
            if (buf[i] != static_cast<std::uint8_t>((got + i) * 31)) ok = false;
        }
        got += n;
    }
    writer.join();
    CHECK(got == total);
    CHECK(ok);
}

namespace {

/// A minimal client that only knows a byte transport.
template <sim::byte_transport T>
struct mini_client {
    explicit mini_client(T& p) : port(&p) {}
    T* port;
    arcos::decoder decoder{arcos::client_packet_types()};
    std::vector<arcos::packet> got;

    void send(const arcos::packet& p) { port->write(p.wire().data(), p.wire().size()); }
    void poll(double now) {
        std::uint8_t buf[256];
        for (std::size_t n; (n = port->read(buf, sizeof buf)) != 0;) {
            decoder.feed(arcos::byte_span{buf, n}, now, [this](arcos::packet_view p) { got.emplace_back(p); });
        }
    }
};

}  // namespace

TEST_CASE("link: a client on the in-process link drives the robot") {
    static sim::world w;
    w.clear();
    w.add_wall({{3, -5}, {3, 5}});
    sim::robot bot{w};
    sim::arcos_server server{bot};
    sim::in_process link{server};
    mini_client<sim::link_endpoint<8192>> client{link.client()};

    double t = 0;
    const auto run = [&](double dt) {
        for (int i = 0; i != static_cast<int>(dt / 0.01 + 0.5); ++i) {
            link.step(0.01);
            t += 0.01;
            client.poll(t);
        }
    };
    client.send(arcos::cmd::sync0());
    run(0.01);
    client.send(arcos::cmd::sync1());
    run(0.01);
    client.send(arcos::cmd::sync2());
    run(0.01);
    REQUIRE(client.got.size() == 3);
    const auto who = arcos::parse_sync2_reply(client.got[2].view());
    REQUIRE(who);
    const auto* params = arcos::find_params(who->subclass);
    REQUIRE(params == &arcos::p3dx_sh);
    client.send(arcos::command_packet(arcos::command::open, 1));
    client.send(arcos::cmd::enable(true));
    client.send(arcos::cmd::vel(400));
    client.got.clear();
    // ARIA's way: resend the set point every 0.5 s, PULSE otherwise.
    for (int i = 0; i != 20; ++i) {
        run(0.5);
        client.send(arcos::cmd::vel(400));
    }
    arcos::robot_state s;
    arcos::odometry odo;
    arcos::pose pose;
    for (const auto& p : client.got) {
        if (arcos::is_sip_type(p.type()) && arcos::decode_sip(p.view(), *params, s) == arcos::sip_status::ok) {
            pose = odo.update(s, *params);
        }
    }
    CHECK(client.got.size() == 100);
    // It drove until the wall stopped it: 3 m minus its radius.
    CHECK(pose.x == doctest::Approx(2.75).epsilon(0.001));
    CHECK(s.left_stall);
    CHECK(s.right_stall);
    CHECK(s.front_bumpers != 0);
    // Disc 3 (166 mm ahead, looking 10 degrees left) is 84 mm from the wall.
    CHECK(s.sonar[3].range == doctest::Approx((3.0 - 2.75 - 0.166) / std::cos(10 * sim::deg_to_rad)).epsilon(0.02));
}

TEST_CASE("link: closing the client's end hangs up; reconnect opens it again") {
    static sim::world w;
    w.clear();
    sim::robot bot{w};
    sim::arcos_server server{bot};
    sim::in_process link{server};
    auto& c = link.client();
    CHECK(c.is_open());
    CHECK(c.describe() == "in-process");
    CHECK(c.last_error().empty());
    const auto sync0 = arcos::cmd::sync0();
    CHECK(c.write(sync0.wire().data(), sync0.size()) == sync0.size());
    link.step(0.01);
    CHECK(c.available() == 6);
    CHECK(server.state() == sim::server_state::sync1);

    c.close();
    CHECK_FALSE(c.is_open());
    CHECK_FALSE(c.last_error().empty());
    std::uint8_t buf[16];
    CHECK(c.read(buf, sizeof buf) == 0);
    CHECK(c.write(sync0.wire().data(), sync0.size()) == 0);
    link.step(0.01);
    CHECK(server.state() == sim::server_state::sync0);  // the session ended
    CHECK_FALSE(link.connected());

    link.reconnect();
    CHECK(link.connected());
    CHECK(c.is_open());
    CHECK(c.available() == 0);
    CHECK(c.write(sync0.wire().data(), sync0.size()) == sync0.size());
    link.step(0.01);
    CHECK(c.read(buf, sizeof buf) == 6);
    CHECK(server.state() == sim::server_state::sync1);
}
