// The serial path: opening errors, and the whole client over a
// pseudo-terminal whose master side a thread bridges to the simulated
// Pioneer's server state machine, in real time. Every wait is bounded.
#include <fcntl.h>
#include <poll.h>
#include <stdlib.h>
#include <termios.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <cmath>
#include <string>
#include <thread>

#include <doctest/doctest.h>

#include "borg/body/body_controller.hpp"
#include "borg/body/pioneer_connection.hpp"
#include "borg/body/serial_port.hpp"
#include "borg/sim/robot.hpp"
#include "borg/sim/server.hpp"
#include "borg/sim/world.hpp"
#include "client_test_util.hpp"

using namespace client_test;
using namespace borg::body::actions;

namespace {

/// A pseudo-terminal: the slave is the "serial port", the master is
/// bridged to an ARCOS server by a thread, on the real clock.
struct pty_sim {
    sim::world world{};
    sim::robot bot{world};
    sim::arcos_server server{bot};
    int master = -1;
    std::string slave;
    std::atomic<bool> stop{false};
    std::atomic<std::uint64_t> bytes_in{0};
    std::thread thread;

    pty_sim() {
        master = ::posix_openpt(O_RDWR | O_NOCTTY);
        REQUIRE(master >= 0);
        REQUIRE(::grantpt(master) == 0);
        REQUIRE(::unlockpt(master) == 0);
        const char* name = ::ptsname(master);
        REQUIRE(name != nullptr);
        slave = name;
        const int flags = ::fcntl(master, F_GETFL, 0);
        ::fcntl(master, F_SETFL, flags | O_NONBLOCK);
        thread = std::thread([this] { bridge(); });
    }
    ~pty_sim() {
        stop = true;
        thread.join();
        ::close(master);
    }

    void bridge() {
        auto last = std::chrono::steady_clock::now();
        std::array<std::uint8_t, 1024> buf{};
        while (!stop.load()) {
            pollfd p{master, POLLIN, 0};
            ::poll(&p, 1, 5);
            for (;;) {
                const ssize_t n = ::read(master, buf.data(), buf.size());
                if (n <= 0) break;  // EAGAIN, or EIO while no slave is open
                bytes_in += static_cast<std::uint64_t>(n);
                server.receive({buf.data(), static_cast<std::size_t>(n)});
            }
            const auto now = std::chrono::steady_clock::now();
            server.step_ns(std::chrono::duration_cast<std::chrono::nanoseconds>(now - last).count());
            last = now;
            while (server.pending() != 0) {
                const auto chunk = server.peek();
                const ssize_t n = ::write(master, chunk.data(), chunk.size());
                if (n <= 0) break;
                server.consume(static_cast<std::size_t>(n));
            }
        }
    }
};

}  // namespace

TEST_CASE("serial: opening errors say what and why") {
    SUBCASE("no such device") {
        const auto p = body::serial_port::open("/dev/ttyUSB-borg-missing", 9600);
        REQUIRE_FALSE(p.ok());
        CHECK(std::string{p.error()} == "cannot open /dev/ttyUSB-borg-missing: No such file or directory");
    }
    SUBCASE("not a terminal") {
        const auto p = body::serial_port::open("/dev/null", 9600);
        REQUIRE_FALSE(p.ok());
        CHECK(std::string{p.error()} == "cannot open /dev/null: not a serial port (Inappropriate ioctl for device)");
    }
    SUBCASE("a baud rate the port cannot do") {
        const auto p = body::serial_port::open("/dev/ttyS0", 12345);
        REQUIRE_FALSE(p.ok());
        CHECK(std::string{p.error()} ==
              "cannot open /dev/ttyS0: unsupported baud rate 12345 (use 9600, 19200, 38400, 57600 or 115200)");
    }
    CHECK(body::serial_port::supported_baud(9600));
    CHECK(body::serial_port::supported_baud(19200));
    CHECK(body::serial_port::supported_baud(38400));
    CHECK(body::serial_port::supported_baud(57600));
    CHECK(body::serial_port::supported_baud(115200));
    CHECK_FALSE(body::serial_port::supported_baud(100));
}

TEST_CASE("serial: raw mode at each baud rate on a pseudo-terminal") {
    const int master = ::posix_openpt(O_RDWR | O_NOCTTY);
    REQUIRE(master >= 0);
    REQUIRE(::grantpt(master) == 0);
    REQUIRE(::unlockpt(master) == 0);
    const std::string slave = ::ptsname(master);
    for (const int baud : {9600, 19200, 38400, 57600, 115200}) {
        CAPTURE(baud);
        auto port = body::serial_port::open(slave, baud);
        REQUIRE_MESSAGE(port.ok(), port.error().c_str());
        CHECK(port->describe() == slave);
        CHECK(port->baud() == baud);
        termios tio{};
        REQUIRE(::tcgetattr(port->fd(), &tio) == 0);
        CHECK((tio.c_lflag & (ECHO | ICANON | ISIG)) == 0);
        CHECK((tio.c_oflag & OPOST) == 0);
        CHECK((tio.c_cflag & CSIZE) == CS8);
        // Bytes either way, untranslated (0x0D stays 0x0D, 0xFA passes).
        const std::uint8_t out[] = {0xFA, 0xFB, 0x0D, 0x0A, 0x00, 0x7F};
        CHECK(port->write(out, sizeof out) == sizeof out);
        std::uint8_t got[16]{};
        pollfd p{master, POLLIN, 0};
        REQUIRE(::poll(&p, 1, 1000) == 1);
        CHECK(::read(master, got, sizeof got) == static_cast<ssize_t>(sizeof out));
        CHECK(std::equal(out, out + sizeof out, got));
        CHECK(::write(master, out, sizeof out) == static_cast<ssize_t>(sizeof out));
        REQUIRE(port->wait_readable(1.0));
        std::uint8_t back[16]{};
        CHECK(port->read(back, sizeof back) == sizeof out);
        CHECK(std::equal(out, out + sizeof out, back));
        CHECK(port->read(back, sizeof back) == 0);  // nothing more: does not block
        port->close();
        CHECK_FALSE(port->is_open());
    }
    ::close(master);
}

TEST_CASE("serial: the client drives the simulated Pioneer over a pseudo-terminal") {
    pty_sim s;
    auto port = body::serial_port::open(s.slave, 9600);
    REQUIRE_MESSAGE(port.ok(), port.error().c_str());
    body::pioneer_connection robot{std::move(*port), {.connect_timeout = 5.0, .enable_motors = true}};
    const auto start = std::chrono::steady_clock::now();
    REQUIRE_MESSAGE(robot.connect(), std::string{robot.error()});
    CHECK(elapsed_since(start) < 3.0);
    CHECK(robot.robot_name() == "pioneer-sim");
    CHECK(robot.params() == &arcos::p3dx_sh);
    CHECK(std::string{robot.message()} == "connected to " + s.slave + ": pioneer-sim (Pioneer p3dx-sh)");

    body::body_controller b{robot};
    const double end = robot.now() + 1.5;
    while (robot.now() < end) {
        b.pioneer(0).act(MOVEFORWARD, 0.4);
        b.update();
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    CHECK(robot.state().sips >= 10);
    CHECK(robot.state().pose.x > 0.2);
    CHECK(robot.state().sip.motors_enabled);
    robot.disconnect();
    CHECK(robot.status() == body::link_status::closed);
}
