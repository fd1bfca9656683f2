// Helpers for the real-time TCP tests of the simulator: a plain POSIX
// socket client that decodes what the robot sends, the handshake, and a
// tcp_server run in a thread whose log lines are kept with their times.
// Every wait has a timeout, so a broken server fails a test instead of
// hanging it.
#pragma once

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
#include <memory>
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

namespace tcp_test {

namespace sim = borg::sim;
namespace arcos = borg::body::arcos;

using clock_type = std::chrono::steady_clock;

inline double since(clock_type::time_point t0) { return std::chrono::duration<double>(clock_type::now() - t0).count(); }


/// A blocking-free client on a plain socket.
class tcp_client {
public:
    tcp_client() = default;
    tcp_client(const tcp_client&) = delete;
    tcp_client& operator=(const tcp_client&) = delete;
    ~tcp_client() { close(); }

    /// Connects; a receive buffer of `rcvbuf` bytes if not 0 (set before connecting).
    bool connect(std::uint16_t port, int rcvbuf = 0) {
        close();
        fd_ = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
        if (fd_ < 0) return false;
        if (rcvbuf > 0) ::setsockopt(fd_, SOL_SOCKET, SO_RCVBUF, &rcvbuf, sizeof rcvbuf);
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
    /// Raw bytes; false unless all were sent.
    bool send_bytes(const std::uint8_t* data, std::size_t n) {
        return fd_ >= 0 && ::send(fd_, data, n, MSG_NOSIGNAL) == static_cast<ssize_t>(n);
    }
    [[nodiscard]] int fd() const { return fd_; }
    [[nodiscard]] bool eof() const { return eof_; }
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
inline bool handshake(tcp_client& c) {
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
/// A server thread, stopped and joined however the test ends; its log
/// lines are kept with the time they were logged.
struct served {
    sim::world world;
    sim::robot bot{world};
    sim::arcos_server server;
    sim::tcp_server tcp;
    std::atomic<bool> stop{false};
    std::mutex log_mutex;
    std::vector<std::string> log;
    std::vector<clock_type::time_point> log_times;
    std::thread thread;

    explicit served(const sim::tcp_options& to = {"127.0.0.1", 0, true}, const sim::server_options& so = {})
        : server(bot, so), tcp(server, to) {}

    bool start() {
        tcp.set_log([this](std::string_view s) {
            std::lock_guard<std::mutex> lock{log_mutex};
            log.emplace_back(s);
            log_times.push_back(clock_type::now());
        });
        std::string error;
        if (!tcp.start(error)) {
            MESSAGE("tcp start: ", error);
            return false;
        }
        thread = std::thread([this] { tcp.run(stop); });
        return true;
    }
    void join() {
        stop = true;
        if (thread.joinable()) thread.join();
    }
    ~served() { join(); }
    bool logged(std::string_view part) { return count(part) != 0; }
    /// Log lines that contain `part`.
    std::size_t count(std::string_view part) {
        std::lock_guard<std::mutex> lock{log_mutex};
        std::size_t n = 0;
        for (const auto& l : log) n += l.find(part) != std::string::npos ? 1 : 0;
        return n;
    }
    /// The first line that contains `part`, and when it was logged.
    std::optional<std::pair<std::string, clock_type::time_point>> find(std::string_view part) {
        std::lock_guard<std::mutex> lock{log_mutex};
        for (std::size_t i = 0; i != log.size(); ++i) {
            if (log[i].find(part) != std::string::npos) return std::make_pair(log[i], log_times[i]);
        }
        return std::nullopt;
    }
    std::size_t lines() {
        std::lock_guard<std::mutex> lock{log_mutex};
        return log.size();
    }
    std::string all() {
        std::lock_guard<std::mutex> lock{log_mutex};
        std::string out;
        for (const auto& l : log) out += l + "\n";
        return out;
    }
};

/// Tries connect + handshake every 50 ms (a client refused while the
/// slot is taken tries again) until it works or `timeout` s passed; the
/// time it took, or nothing.
inline std::optional<double> connect_when_free(tcp_client& c, std::uint16_t port, double timeout,
                                               const std::function<void()>& between = {}) {
    const auto t0 = clock_type::now();
    while (since(t0) < timeout) {
        if (c.connect(port) && handshake(c) && c.wait_sip(1.0)) return since(t0);
        c.close();
        if (between) between();
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    return std::nullopt;
}

}  // namespace tcp_test
