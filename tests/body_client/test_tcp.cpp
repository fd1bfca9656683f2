// The client over loopback TCP, in real time: against pioneer-sim's TCP
// server on an ephemeral port (handshake, SIPs into memory, driving and
// turning), against a closed port, and against a peer that accepts the
// connection and never says a word. Every wait is bounded.
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <string>
#include <thread>

#include <doctest/doctest.h>

#include "behaviors.hpp"
#include "borg/body/body_controller.hpp"
#include "borg/body/pioneer_connection.hpp"
#include "borg/body/robot_memory.hpp"
#include "borg/body/tcp_client.hpp"
#include "borg/memory.hpp"
#include "borg/sim/robot.hpp"
#include "borg/sim/server.hpp"
#include "borg/sim/tcp_server.hpp"
#include "borg/sim/world.hpp"
#include "client_test_util.hpp"

using namespace client_test;
using namespace borg::body::actions;

namespace {

/// pioneer-sim's server on 127.0.0.1 and a free port, in a thread.
struct tcp_sim {
    sim::world world{};
    sim::robot bot{world};
    sim::arcos_server server{bot};
    sim::tcp_server tcp{server, {.bind = "127.0.0.1", .port = 0}};
    std::atomic<bool> stop{false};
    std::thread thread;

    tcp_sim() {
        std::string err;
        REQUIRE_MESSAGE(tcp.start(err), err);
        thread = std::thread([this] { tcp.run(stop); });
    }
    ~tcp_sim() {
        stop = true;
        thread.join();
    }
    [[nodiscard]] std::uint16_t port() const { return tcp.port(); }
};

/// A port nothing listens on: bound once, then released.
std::uint16_t closed_port() {
    const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    a.sin_port = 0;
    REQUIRE(::bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0);
    socklen_t len = sizeof a;
    ::getsockname(fd, reinterpret_cast<sockaddr*>(&a), &len);
    ::close(fd);
    return ntohs(a.sin_port);
}

using tcp_connection = body::pioneer_connection<body::tcp_client>;

/// Runs the body for `dt` real seconds, every 10 ms, calling each(now) first.
template <class Body, class Memory, class Each>
void run_for(Body& b, Memory& m, double dt, Each&& each) {
    const double end = b.now() + dt;
    while (b.now() < end) {
        each(b.now());
        b.update(m);
        m.set_now(b.now());
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
}

}  // namespace

TEST_CASE("tcp: connect, SIPs into memory, drive forward, turn") {
    tcp_sim s;
    auto link = body::tcp_client::connect("127.0.0.1", s.port(), 2.0);
    REQUIRE_MESSAGE(link.ok(), link.error().c_str());
    CHECK(link->describe() == "127.0.0.1:" + std::to_string(s.port()));
    tcp_connection robot{std::move(*link), {.connect_timeout = 5.0, .enable_motors = true}};
    const auto start = std::chrono::steady_clock::now();
    REQUIRE_MESSAGE(robot.connect(), std::string{robot.error()});
    CHECK(elapsed_since(start) < 3.0);
    CHECK(robot.robot_subclass() == "p3dx-sh");
    CHECK(robot.config().has_value());

    body::body_controller bodyc{robot};
    borg::memory<bc::memory_schema> m;
    auto& pioneer = bodyc.pioneer(0);

    // SIPs into memory.
    run_for(bodyc, m, 0.5, [](double) {});
    CHECK(m.value<"robot.connected">() == true);
    CHECK(m.value<"robot.motors">() == true);
    REQUIRE(m.value<"robot.battery">().has_value());
    CHECK(*m.value<"robot.battery">() == doctest::Approx(13.0).epsilon(0.01));
    CHECK(m.holds(borg::isnow(bc::mem::robot_connected == true)));

    // Forward: robot.x grows.
    run_for(bodyc, m, 1.5, [&](double) { pioneer.act(MOVEFORWARD, 0.4); });
    REQUIRE(m.value<"robot.x">().has_value());
    const double x = *m.value<"robot.x">();
    CHECK(x > 0.2);
    CHECK(std::fabs(*m.value<"robot.y">()) < 0.02);
    CHECK(*m.value<"robot.vel">() > 0.2);

    // Turn left on the spot: robot.th changes, x stays about put.
    run_for(bodyc, m, 1.5, [&](double) {
        pioneer.act(MOVEFORWARD, 0.0);
        pioneer.act(TURNLEFT, 0.6);
    });
    CHECK(*m.value<"robot.th">() > 0.3);
    CHECK(*m.value<"robot.x">() < x + 0.25);
    CHECK(*m.value<"robot.rotvel">() > 0.2);

    pioneer.stop();
    run_for(bodyc, m, 0.3, [](double) {});
    robot.disconnect();
    CHECK(robot.status() == body::link_status::closed);
    // The server hangs up after CLOSE and waits for the next client.
    const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(3);
    while (s.tcp.has_client() && std::chrono::steady_clock::now() < until)
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    CHECK_FALSE(s.tcp.has_client());
}

TEST_CASE("tcp: a closed port is refused with a clear error") {
    const std::uint16_t port = closed_port();
    const auto link = body::tcp_client::connect("127.0.0.1", port, 2.0);
    REQUIRE_FALSE(link.ok());
    CHECK(std::string{link.error()} == "cannot connect to 127.0.0.1:" + std::to_string(port) + ": Connection refused");
}

TEST_CASE("tcp: a host name that does not resolve") {
    const auto link = body::tcp_client::connect("no-such-host.invalid", 8101, 2.0);
    REQUIRE_FALSE(link.ok());
    CHECK(std::string{link.error()}.rfind("cannot connect to no-such-host.invalid:8101: ", 0) == 0);
}

TEST_CASE("tcp: a peer that accepts and never answers: no answer to SYNC0") {
    // A listening socket nobody reads: the kernel completes the connection.
    const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    REQUIRE(::bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0);
    REQUIRE(::listen(fd, 4) == 0);
    socklen_t len = sizeof a;
    ::getsockname(fd, reinterpret_cast<sockaddr*>(&a), &len);
    const std::uint16_t port = ntohs(a.sin_port);

    auto link = body::tcp_client::connect("127.0.0.1", port, 2.0);
    REQUIRE_MESSAGE(link.ok(), link.error().c_str());
    tcp_connection robot{std::move(*link), {.sync_timeout = 0.2, .max_tries = 5}};
    const auto start = std::chrono::steady_clock::now();
    CHECK_FALSE(robot.connect());
    const double took = elapsed_since(start);
    CHECK(took >= 0.95);  // 5 tries of 0.2 s
    CHECK(took < 3.0);
    CHECK(std::string{robot.error()} ==
          "cannot connect to 127.0.0.1:" + std::to_string(port) + ": no answer to SYNC0 after 5 tries");
    robot.disconnect();
    ::close(fd);
}

TEST_CASE("tcp: the robot hangs up: the link is reported closed") {
    tcp_sim s;
    auto link = body::tcp_client::connect("127.0.0.1", s.port(), 2.0);
    REQUIRE(link.ok());
    tcp_connection robot{std::move(*link), {.connect_timeout = 5.0}};
    REQUIRE(robot.connect());
    // CLOSE sent by hand: the server ends the session and hangs up.
    robot.send(arcos::command_packet(arcos::command::close, 1));
    const double end = robot.now() + 3.0;
    while (robot.status() == body::link_status::connected && robot.now() < end) {
        robot.update();
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    CHECK(robot.status() == body::link_status::closed);
    CHECK(std::string{robot.message()}.find("was closed") != std::string::npos);
}
