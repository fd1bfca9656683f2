// The server over a pseudo-terminal, in real time: borg's serial_port
// client opens the symlink, runs a session, closes, and opens it again
// for a fresh one; a client that opens the port and says nothing is
// dropped by the handshake timeout (the pty is replaced behind the same
// symlink) and the next client is served; the symlink is removed at the
// end, and a path that is a regular file is refused. Every wait is bounded.
#include <fcntl.h>
#include <poll.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include <doctest/doctest.h>

#include "borg/body/pioneer_connection.hpp"
#include "borg/body/serial_port.hpp"
#include "borg/sim/pty_server.hpp"
#include "borg/sim/robot.hpp"
#include "borg/sim/server.hpp"
#include "borg/sim/world.hpp"

namespace sim = borg::sim;
namespace body = borg::body;
using clock_type = std::chrono::steady_clock;

namespace {

double since(clock_type::time_point t0) { return std::chrono::duration<double>(clock_type::now() - t0).count(); }

std::string temp_path(const char* what) {
    return std::string{"/tmp/borg-sim-test-"} + std::to_string(::getpid()) + "-" + what;
}

bool exists(const std::string& path) {
    struct stat st{};
    return ::lstat(path.c_str(), &st) == 0;
}

struct pty_served {
    sim::world world;
    sim::robot bot{world};
    sim::arcos_server server{bot};
    sim::pty_server pty;
    std::atomic<bool> stop{false};
    std::mutex log_mutex;
    std::vector<std::string> log;
    std::thread thread;

    explicit pty_served(sim::pty_options o) : pty(server, std::move(o)) {}
    bool start() {
        pty.set_log([this](std::string_view s) {
            std::lock_guard<std::mutex> lock{log_mutex};
            log.emplace_back(s);
        });
        std::string error;
        if (!pty.start(error)) {
            MESSAGE("pty start: ", error);
            return false;
        }
        thread = std::thread([this] { pty.run(stop); });
        return true;
    }
    void join() {
        stop = true;
        if (thread.joinable()) thread.join();
        pty.close();
    }
    ~pty_served() { join(); }
    std::size_t count(std::string_view part) {
        std::lock_guard<std::mutex> lock{log_mutex};
        std::size_t n = 0;
        for (const auto& l : log) n += l.find(part) != std::string::npos ? 1 : 0;
        return n;
    }
};

/// Opens `path` as borg's client does, connects, reads SIPs for `for_s`, disconnects; the SIPs seen.
std::uint64_t session(const std::string& path, double for_s) {
    auto port = body::serial_port::open(path, 9600);
    REQUIRE_MESSAGE(port.ok(), port.error().c_str());
    body::pioneer_connection robot{std::move(*port), {.connect_timeout = 5.0}};
    REQUIRE_MESSAGE(robot.connect(), std::string{robot.error()});
    CHECK(robot.robot_name() == "pioneer-sim");
    const auto t0 = clock_type::now();
    while (since(t0) < for_s) {
        robot.update();
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    const auto sips = robot.state().sips;
    CHECK(robot.status() == body::link_status::connected);
    robot.disconnect();
    return sips;
}

}  // namespace

TEST_CASE("pty: the serial client connects through the symlink, closes, and connects again") {
    const std::string path = temp_path("pty");
    ::unlink(path.c_str());
    auto s = std::make_unique<pty_served>(sim::pty_options{path, false, {}});
    REQUIRE(s->start());
    REQUIRE(exists(path));
    const std::string device = s->pty.device();
    CHECK(device.rfind("/dev/pts/", 0) == 0);
    CHECK(s->count("serving on pty " + device + " (" + path + ")") == 1);

    CHECK(session(path, 1.0) >= 5);
    // The server sees the close (it checks every 20 ms), then the next open is a fresh session.
    const auto t0 = clock_type::now();
    while (s->count("client closed the port") == 0 && since(t0) < 2.0) {
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    CHECK(s->count("client closed the port") == 1);
    CHECK(session(path, 1.0) >= 5);
    const auto t1 = clock_type::now();
    while (s->count("client closed the port") < 2 && since(t1) < 2.0) {
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }

    s->join();
    CHECK(s->count("client opened " + path) == 2);
    CHECK(s->count("client sent CLOSE") == 2);
    CHECK(s->count("client closed the port") == 2);
    CHECK(s->count("handshake done") == 2);
    CHECK(s->count("session open") == 2);
    CHECK(s->count("removed the symlink " + path) == 1);
    CHECK_FALSE(exists(path));
}

TEST_CASE("pty: a client that opens the port and says nothing is dropped; the next one is served") {
    const std::string path = temp_path("silent");
    ::unlink(path.c_str());
    constexpr double timeout = 1.0;
    sim::pty_options o{path, false, {}};
    o.session.handshake_timeout = timeout;
    auto s = std::make_unique<pty_served>(o);
    REQUIRE(s->start());
    const std::string first_device = s->pty.device();

    const int silent = ::open(path.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK);
    REQUIRE(silent >= 0);
    const auto t0 = clock_type::now();
    // The server closes that pty: the silent client's end hangs up.
    bool hung_up = false;
    while (!hung_up && since(t0) < timeout + 2.0) {
        pollfd p{silent, POLLIN, 0};
        hung_up = ::poll(&p, 1, 100) > 0 && (p.revents & (POLLHUP | POLLERR)) != 0;
    }
    const double dropped_after = since(t0);
    ::close(silent);
    CHECK(hung_up);
    MESSAGE("silent pty client dropped after ", dropped_after, " s");
    CHECK(dropped_after < timeout + 1.0);

    CHECK(session(path, 0.5) >= 2);
    CHECK(since(t0) < timeout + 1.0 + 5.0);
    s->join();
    CHECK(s->count("no session opened by " + path) == 1);
    CHECK(s->count("serving on pty ") == 2);  // the first and its replacement
    CHECK(s->pty.replacements() == 1);
    CHECK_FALSE(exists(path));
}

TEST_CASE("pty: a path that is not a symlink is never replaced") {
    const std::string path = temp_path("file");
    {
        const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
        REQUIRE(fd >= 0);
        REQUIRE(::write(fd, "keep", 4) == 4);
        ::close(fd);
    }
    sim::world w;
    sim::robot bot{w};
    sim::arcos_server server{bot};
    sim::pty_server pty{server, {path, false, {}}};
    std::string error;
    CHECK_FALSE(pty.start(error));
    CHECK(error == path + " exists and is not a symlink: not replacing it");
    struct stat st{};
    REQUIRE(::lstat(path.c_str(), &st) == 0);
    CHECK(S_ISREG(st.st_mode));
    CHECK(st.st_size == 4);
    ::unlink(path.c_str());
    sim::pty_server nowhere{server, {"/no-such-dir-borg/pty", false, {}}};
    CHECK_FALSE(nowhere.start(error));
    CHECK(error.find("cannot create the symlink /no-such-dir-borg/pty: No such file or directory") != std::string::npos);
}
