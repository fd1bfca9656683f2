// Two pioneer-sim processes, one executive: the test starts two simulators
// on free ports (--port 0, the port read from the line each prints), opens
// a TCP connection to each, and runs two_robots.config's both_robots on a
// body of two Pioneers (robot_keys<"left.", "right.">) in real time until
// pioneer(0)'s m.isnow(left.robot.x >= 1.0) and pioneer(1)'s
// m.isnow(right.robot.th >= pi/2) both held, within 20 s. Each simulator
// logs the commands it received (--log-commands): the left one's are only
// VEL, the right one's only RVEL. Both processes are stopped (SIGTERM, then
// SIGKILL) on every path, a failed check included, and die with the test
// (PR_SET_PDEATHSIG) if it crashes. BORG_TEST_PIONEER_SIM is the path of
// the pioneer-sim target, set by CMake.
#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <numbers>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include <doctest/doctest.h>

#include "borg/body/body_controller.hpp"
#include "borg/body/robot_keys.hpp"
#include "borg/body/tcp_client.hpp"
#include "borg/executive.hpp"
#include "client_test_util.hpp"
#include "two_robots.hpp"

#ifndef BORG_TEST_PIONEER_SIM
#error "BORG_TEST_PIONEER_SIM must be the path of pioneer-sim (tests/body_client/CMakeLists.txt sets it)"
#endif

using namespace client_test;
using namespace borg::body::actions;

// A finished behavior leaves its robot's last set point: the parent stops
// each robot when its child has finished.
struct two::both_robots_1 {
    void update(auto& ctx) {
        if (ctx.child(two::children::both_robots_1::drive).finished()) ctx.body().pioneer(0).stop();
        if (ctx.child(two::children::both_robots_1::turn).finished()) ctx.body().pioneer(1).stop();
    }
};
struct two::drive_left_ahead_1 {
    void update(auto& ctx) { ctx.body().pioneer(0).act(MOVEFORWARD, 0.4); }
};
struct two::turn_right_quarter_1 {
    void update(auto& ctx) { ctx.body().pioneer(1).act(TURNLEFT, 0.6); }
};

namespace {

using clock_type = std::chrono::steady_clock;

/// A pioneer-sim process whose stdout and stderr the test reads. The
/// destructor stops it: SIGTERM, up to 3 s for it to exit, then SIGKILL.
class sim_process {
public:
    explicit sim_process(std::vector<std::string> args) {
        args.insert(args.begin(), BORG_TEST_PIONEER_SIM);
        std::vector<char*> argv;
        for (auto& a : args) argv.push_back(a.data());
        argv.push_back(nullptr);
        int fds[2];
        if (pipe(fds) != 0) {
            error_ = "pipe failed";
            return;
        }
        const pid_t parent = getpid();
        pid_ = fork();
        if (pid_ == 0) {
            // The child: die with the test, write to the pipe, become pioneer-sim.
            prctl(PR_SET_PDEATHSIG, SIGKILL);
            if (getppid() != parent) _exit(126);
            dup2(fds[1], STDOUT_FILENO);
            dup2(fds[1], STDERR_FILENO);
            close(fds[0]);
            close(fds[1]);
            execv(argv[0], argv.data());
            _exit(127);
        }
        close(fds[1]);
        out_ = fds[0];
        if (pid_ < 0) error_ = "fork failed";
        fcntl(out_, F_SETFL, fcntl(out_, F_GETFL) | O_NONBLOCK);
    }
    sim_process(const sim_process&) = delete;
    sim_process& operator=(const sim_process&) = delete;
    ~sim_process() {
        stop();
        if (out_ >= 0) close(out_);
    }

    /// Stops the process (once); returns its exit status, or -1 if it had to be killed or did not exit normally.
    int stop() {
        if (pid_ <= 0) return status_;
        kill(pid_, SIGTERM);
        const auto deadline = clock_type::now() + std::chrono::seconds(3);
        int st = 0;
        pid_t got = 0;
        while ((got = waitpid(pid_, &st, WNOHANG)) == 0 && clock_type::now() < deadline) {
            drain(10);
        }
        if (got == 0) {
            kill(pid_, SIGKILL);
            waitpid(pid_, &st, 0);
            status_ = -1;
        } else {
            status_ = got == pid_ && WIFEXITED(st) ? WEXITSTATUS(st) : -1;
        }
        pid_ = -1;
        drain(0);
        return status_;
    }

    /// Reads what the process printed, waiting at most `ms` for the first bytes.
    void drain(int ms) {
        if (out_ < 0) return;
        pollfd p{out_, POLLIN, 0};
        if (poll(&p, 1, ms) <= 0) return;
        char buf[4096];
        for (;;) {
            const ssize_t n = read(out_, buf, sizeof buf);
            if (n <= 0) break;
            text_.append(buf, static_cast<std::size_t>(n));
        }
    }

    /// The port of its "listening on ADDRESS:PORT" line, waiting at most `limit` s.
    std::optional<int> port(double limit) {
        const auto deadline = clock_type::now() + std::chrono::duration<double>(limit);
        while (clock_type::now() < deadline) {
            drain(20);
            const auto at = text_.find("listening on ");
            if (at != std::string::npos) {
                const auto eol = text_.find(' ', at + 13);
                const auto colon = text_.rfind(':', eol);
                if (eol != std::string::npos && colon != std::string::npos && colon > at)
                    return std::atoi(text_.c_str() + colon + 1);
            }
            int st = 0;
            if (pid_ > 0 && waitpid(pid_, &st, WNOHANG) == pid_) {
                pid_ = -1;
                drain(0);
                return std::nullopt;
            }
        }
        return std::nullopt;
    }

    [[nodiscard]] const std::string& output() const noexcept { return text_; }
    [[nodiscard]] const std::string& error() const noexcept { return error_; }

    /// The values of the logged commands "<- NAME value".
    [[nodiscard]] std::vector<int> values_of(const std::string& name) const {
        std::vector<int> out;
        const std::string key = "<- " + name + " ";
        for (std::size_t at = text_.find(key); at != std::string::npos; at = text_.find(key, at + 1))
            out.push_back(std::atoi(text_.c_str() + at + key.size()));
        return out;
    }

private:
    pid_t pid_ = -1;
    int out_ = -1;
    int status_ = -1;
    std::string text_;
    std::string error_;
};

bool all_zero(const std::vector<int>& v) {
    for (const int x : v) {
        if (x != 0) return false;
    }
    return true;
}

}  // namespace

TEST_CASE("two pioneer-sim processes, one executive over TCP: pioneer(0) drives ahead, pioneer(1) turns") {
    const auto test_start = clock_type::now();
    sim_process left{{"--port", "0", "--bind", "127.0.0.1", "--log-commands"}};
    sim_process right{{"--port", "0", "--bind", "127.0.0.1", "--log-commands"}};
    REQUIRE_MESSAGE(left.error().empty(), left.error());
    REQUIRE_MESSAGE(right.error().empty(), right.error());
    const auto left_port = left.port(5.0);
    const auto right_port = right.port(5.0);
    REQUIRE_MESSAGE(left_port.has_value(), "the left pioneer-sim printed no port:\n", left.output());
    REQUIRE_MESSAGE(right_port.has_value(), "the right pioneer-sim printed no port:\n", right.output());
    REQUIRE(*left_port != *right_port);

    auto left_link = body::tcp_client::connect("127.0.0.1", static_cast<std::uint16_t>(*left_port), 2.0);
    REQUIRE_MESSAGE(left_link.ok(), left_link.error().c_str());
    auto right_link = body::tcp_client::connect("127.0.0.1", static_cast<std::uint16_t>(*right_port), 2.0);
    REQUIRE_MESSAGE(right_link.ok(), right_link.error().c_str());
    const body::connection_options o{.connect_timeout = 5.0, .enable_motors = true};
    body::pioneer_connection<body::tcp_client> left_conn{std::move(*left_link), o};
    body::pioneer_connection<body::tcp_client> right_conn{std::move(*right_link), o};
    REQUIRE_MESSAGE(left_conn.connect(), std::string{left_conn.error()});
    REQUIRE_MESSAGE(right_conn.connect(), std::string{right_conn.error()});

    body::body_controller body{body::robot_keys<"left.", "right.">{}, left_conn, right_conn};
    borg::executive<two::both_robots, decltype(body)> exec{body};
    const double start = body.now();
    exec.start({});
    // The body's I/O every 10 ms, the behaviors every 100 ms; the simulators'
    // output drained as it comes. Bounded: 20 s from the test's start.
    while (exec.status() == borg::status::running && elapsed_since(test_start) < 20.0) {
        for (int i = 0; i != 10; ++i) {
            body.update(exec.memory());
            std::this_thread::sleep_for(std::chrono::milliseconds(10));
        }
        left.drain(0);
        right.drain(0);
        exec.tick(body.now());
    }
    const double took = body.now() - start;
    body.pioneer(0).stop();
    body.pioneer(1).stop();
    for (int i = 0; i != 50; ++i) {  // the stops go out
        body.update(exec.memory());
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    const auto& m = exec.memory();
    const auto lx = m.value(two::mem::left_robot_x);
    const auto lth = m.value(two::mem::left_robot_th);
    const auto rx = m.value(two::mem::right_robot_x);
    const auto rth = m.value(two::mem::right_robot_th);
    left_conn.disconnect();
    right_conn.disconnect();
    const int left_status = left.stop();
    const int right_status = right.stop();

    INFO("left pioneer-sim:\n", left.output());
    INFO("right pioneer-sim:\n", right.output());
    CHECK(elapsed_since(test_start) < 20.0);
    REQUIRE(exec.status() == borg::status::finished);
    CHECK_FALSE(exec.failed());
    CHECK(took > 2.0);  // 1 m at 0.4 m/s, accelerating first
    REQUIRE(lx.has_value());
    REQUIRE(rth.has_value());
    CHECK(*lx >= 1.0);
    CHECK(*lx < 1.4);
    CHECK(std::fabs(lth.value_or(99.0)) < 0.05);
    CHECK(*rth >= std::numbers::pi / 2);
    CHECK(*rth < std::numbers::pi / 2 + 0.4);
    CHECK(std::fabs(rx.value_or(99.0)) < 0.05);

    // Each simulator received only its own robot's commands.
    const auto left_vel = left.values_of("VEL");
    const auto right_rvel = right.values_of("RVEL");
    REQUIRE_FALSE(left_vel.empty());
    REQUIRE_FALSE(right_rvel.empty());
    CHECK(left_vel.front() == 400);
    CHECK(right_rvel.front() == 34);  // 0.6 rad/s in whole deg/s
    CHECK(all_zero(left.values_of("RVEL")));
    CHECK(all_zero(right.values_of("VEL")));
    CHECK(left_status == 0);  // SIGTERM stops pioneer-sim cleanly
    CHECK(right_status == 0);
}
