// The TCP server on loopback, in real time: a plain POSIX socket client
// does the handshake, gets SIPs, drives, is refused as a second client,
// disconnects, connects again, and sends CLOSE. Every wait has a timeout,
// so a broken server fails the test instead of hanging it.
#include <arpa/inet.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstring>
#include <deque>
#include <functional>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include <doctest/doctest.h>

#include "borg/body/arcos/commands.hpp"
#include "borg/body/arcos/decoder.hpp"
#include "borg/body/arcos/identity.hpp"
#include "borg/body/arcos/sip.hpp"
#include "borg/sim/robot.hpp"
#include "borg/sim/server.hpp"
#include "borg/sim/tcp_server.hpp"
#include "borg/sim/world.hpp"

namespace sim = borg::sim;
namespace arcos = borg::body::arcos;

namespace {

using clock_type = std::chrono::steady_clock;

double since(clock_type::time_point t0) { return std::chrono::duration<double>(clock_type::now() - t0).count(); }

/// A blocking-free client on a plain socket.
class tcp_client {
public:
    tcp_client() = default;
    tcp_client(const tcp_client&) = delete;
    tcp_client& operator=(const tcp_client&) = delete;
    ~tcp_client() { close(); }

    bool connect(std::uint16_t port) {
        close();
        fd_ = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
        if (fd_ < 0) return false;
        sockaddr_in a{};
        a.sin_family = AF_INET;
        a.sin_port = htons(port);
        a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
        if (::connect(fd_, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0) {
            close();
            return false;
        }
        const int one = 1;
        ::setsockopt(fd_, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
        eof_ = false;
        inbox_.clear();
        decoder_.reset();
        return true;
    }
    void close() {
        if (fd_ >= 0) ::close(fd_);
        fd_ = -1;
    }
    bool send(const arcos::packet& p) {
        return fd_ >= 0 && ::send(fd_, p.wire().data(), p.wire().size(), MSG_NOSIGNAL) ==
                               static_cast<ssize_t>(p.wire().size());
    }
    /// Reads for up to `timeout` s until a packet satisfies `want` (which is
    /// returned, and everything before it dropped).
    std::optional<arcos::packet> wait_for(const std::function<bool(const arcos::packet&)>& want, double timeout) {
        const auto t0 = clock_type::now();
        for (;;) {
            while (!inbox_.empty()) {
                const arcos::packet p = inbox_.front();
                inbox_.pop_front();
                if (want(p)) return p;
            }
            const double left = timeout - since(t0);
            if (left <= 0 || !read_some(left)) return std::nullopt;
        }
    }
    std::optional<arcos::packet> wait_type(std::uint8_t type, double timeout = 1.5) {
        return wait_for([type](const arcos::packet& p) { return p.type() == type; }, timeout);
    }
    std::optional<arcos::packet> wait_sip(double timeout = 1.5) {
        return wait_for([](const arcos::packet& p) { return arcos::is_sip_type(p.type()); }, timeout);
    }
    /// Whether the server hangs up within `timeout` s.
    bool wait_hang_up(double timeout) {
        const auto t0 = clock_type::now();
        while (!eof_) {
            const double left = timeout - since(t0);
            if (left <= 0) return false;
            if (!read_some(left) && !eof_) return false;
        }
        return true;
    }

private:
    /// Waits up to `timeout` s for bytes; false on timeout or end of stream.
    bool read_some(double timeout) {
        if (fd_ < 0 || eof_) return false;
        pollfd p{fd_, POLLIN, 0};
        const int r = ::poll(&p, 1, static_cast<int>(timeout * 1000) + 1);
        if (r <= 0) return false;
        std::uint8_t buf[2048];
        const ssize_t n = ::recv(fd_, buf, sizeof buf, 0);
        if (n <= 0) {
            eof_ = true;
            return false;
        }
        decoder_.feed(arcos::byte_span{buf, static_cast<std::size_t>(n)}, since(start_),
                      [this](arcos::packet_view v) { inbox_.emplace_back(v); });
        return true;
    }

    int fd_ = -1;
    bool eof_ = false;
    arcos::decoder decoder_{arcos::client_packet_types()};
    std::deque<arcos::packet> inbox_;
    clock_type::time_point start_ = clock_type::now();
};

/// The handshake and OPEN; the identity from SYNC2.
bool handshake(tcp_client& c) {
    if (!c.send(arcos::cmd::sync0()) || !c.wait_type(0)) return false;
    if (!c.send(arcos::cmd::sync1()) || !c.wait_type(1)) return false;
    if (!c.send(arcos::cmd::sync2())) return false;
    const auto reply = c.wait_type(2);
    if (!reply) return false;
    const auto who = arcos::parse_sync2_reply(reply->view());
    if (!who || who->subclass != "p3dx-sh") return false;
    return c.send(arcos::command_packet(arcos::command::open, 1));
}

/// A server thread, stopped and joined however the test ends.
struct served {
    sim::world world;
    sim::robot bot{world};
    sim::arcos_server server{bot};
    sim::tcp_server tcp{server, {"127.0.0.1", 0, true}};
    std::atomic<bool> stop{false};
    std::mutex log_mutex;
    std::vector<std::string> log;
    std::thread thread;

    bool start() {
        tcp.set_log([this](std::string_view s) {
            std::lock_guard<std::mutex> lock{log_mutex};
            log.emplace_back(s);
        });
        std::string error;
        if (!tcp.start(error)) {
            MESSAGE("tcp start: ", error);
            return false;
        }
        thread = std::thread([this] { tcp.run(stop); });
        return true;
    }
    ~served() {
        stop = true;
        if (thread.joinable()) thread.join();
    }
    bool logged(std::string_view part) {
        std::lock_guard<std::mutex> lock{log_mutex};
        for (const auto& l : log) {
            if (l.find(part) != std::string::npos) return true;
        }
        return false;
    }
};

}  // namespace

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
