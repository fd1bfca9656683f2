// borg/sim/tcp_server.hpp - serves a simulated robot's ARCOS over TCP
// (POSIX sockets), on real time.
//
//   borg::sim::tcp_server tcp{srv, {.bind = "127.0.0.1", .port = 8101}};
//   std::string err;
//   if (!tcp.start(err)) die(err);
//   std::atomic<bool> stop{false};
//   tcp.run(stop);                     // until stop becomes true
//
// One client at a time: while one is connected, another that connects is
// told so by being disconnected at once; after the client leaves (it hangs
// up, or sends CLOSE, after which the server hangs up as AMRISim does) the
// next one is accepted and starts a fresh session. The loop polls the
// sockets, waking at least at every SIP cycle, and advances the server by
// the time that really passed (a monotonic clock), so SIPs go out every
// cycle. Sockets are non-blocking; bytes the client does not take wait in
// the server's output queue. Port 0 picks a free port (see port()).
//
// This header is the part of the simulator that allocates (the bind
// address, the log callback) and that needs POSIX; it throws nothing.
#pragma once

#include <arpa/inet.h>
#include <fcntl.h>
#include <netdb.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/socket.h>
#include <sys/types.h>
#include <unistd.h>

#include <array>
#include <atomic>
#include <cerrno>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <functional>
#include <string>
#include <string_view>

#include "borg/sim/server.hpp"
#include "borg/time.hpp"

namespace borg::sim {

struct tcp_options {
    std::string bind = "127.0.0.1";  // a numeric IPv4 or IPv6 address, or "localhost"
    std::uint16_t port = 8101;       // 0: any free port
    bool verbose = false;            // log every handshake step
};

class tcp_server {
public:
    using log_fn = std::function<void(std::string_view)>;

    tcp_server(arcos_server& server, tcp_options options = {}) : server_(&server), opt_(std::move(options)) {}
    ~tcp_server() {
        drop_client(nullptr);
        if (listen_fd_ >= 0) ::close(listen_fd_);
    }
    tcp_server(const tcp_server&) = delete;
    tcp_server& operator=(const tcp_server&) = delete;

    /// Where messages go (client connected, handshake, disconnected, ...).
    void set_log(log_fn fn) { log_ = std::move(fn); }

    /// Binds and listens. False, with the reason in `error`, on failure.
    bool start(std::string& error) {
        std::string host = opt_.bind == "localhost" ? std::string{"127.0.0.1"} : opt_.bind;
        addrinfo hints{};
        hints.ai_family = AF_UNSPEC;
        hints.ai_socktype = SOCK_STREAM;
        hints.ai_flags = AI_NUMERICHOST | AI_PASSIVE | AI_NUMERICSERV;
        addrinfo* found = nullptr;
        const std::string port = std::to_string(opt_.port);
        if (const int rc = ::getaddrinfo(host.c_str(), port.c_str(), &hints, &found); rc != 0 || !found) {
            error = "cannot use the address '" + opt_.bind + "': " + ::gai_strerror(rc);
            return false;
        }
        const int fd = ::socket(found->ai_family, found->ai_socktype | SOCK_CLOEXEC, found->ai_protocol);
        if (fd < 0) {
            error = std::string{"socket: "} + std::strerror(errno);
            ::freeaddrinfo(found);
            return false;
        }
        const int one = 1;
        ::setsockopt(fd, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
        if (::bind(fd, found->ai_addr, found->ai_addrlen) != 0) {
            error = "cannot bind " + opt_.bind + ":" + port + ": " + std::strerror(errno);
            ::close(fd);
            ::freeaddrinfo(found);
            return false;
        }
        ::freeaddrinfo(found);
        if (::listen(fd, 4) != 0 || !set_nonblocking(fd)) {
            error = std::string{"listen: "} + std::strerror(errno);
            ::close(fd);
            return false;
        }
        sockaddr_storage addr{};
        socklen_t len = sizeof addr;
        if (::getsockname(fd, reinterpret_cast<sockaddr*>(&addr), &len) == 0) {
            if (addr.ss_family == AF_INET) {
                port_ = ntohs(reinterpret_cast<const sockaddr_in*>(&addr)->sin_port);
            } else if (addr.ss_family == AF_INET6) {
                port_ = ntohs(reinterpret_cast<const sockaddr_in6*>(&addr)->sin6_port);
            }
        }
        listen_fd_ = fd;
        last_ = clock::now();
        return true;
    }

    /// The port listened on (after start()).
    [[nodiscard]] std::uint16_t port() const noexcept { return port_; }
    [[nodiscard]] const std::string& bind_address() const noexcept { return opt_.bind; }
    [[nodiscard]] bool has_client() const noexcept { return client_fd_ >= 0; }
    /// Clients accepted so far.
    [[nodiscard]] std::uint64_t clients() const noexcept { return clients_; }

    /// Serves until `stop` is true (checked at least every cycle, and when
    /// a signal interrupts the wait).
    void run(const std::atomic<bool>& stop) {
        while (!stop.load(std::memory_order_relaxed)) run_once(0.25);
        drop_client("server stopping: disconnecting the client");
    }

    /// One turn: waits for a socket or the next SIP (at most max_wait s),
    /// advances the server by the real time that passed, reads, writes.
    void run_once(seconds max_wait) {
        if (listen_fd_ < 0) return;
        double wait = server_->until_next_cycle();
        if (max_wait < wait) wait = max_wait;
        const int timeout_ms = wait <= 0 ? 0 : static_cast<int>(wait * 1000.0 + 0.999);
        std::array<pollfd, 2> fds{};
        fds[0] = {listen_fd_, POLLIN, 0};
        nfds_t n = 1;
        if (client_fd_ >= 0) {
            fds[1] = {client_fd_, static_cast<short>(POLLIN | (server_->pending() ? POLLOUT : 0)), 0};
            n = 2;
        }
        const int r = ::poll(fds.data(), n, timeout_ms);
        advance_time();
        if (r < 0) {
            if (errno != EINTR) log_errno("poll");
            return;
        }
        if (client_fd_ >= 0 && (fds[1].revents & (POLLIN | POLLHUP | POLLERR))) read_client();
        if (fds[0].revents & POLLIN) accept_clients();
        handle_events();
        flush();
    }

private:
    using clock = std::chrono::steady_clock;

    static bool set_nonblocking(int fd) noexcept {
        const int flags = ::fcntl(fd, F_GETFL, 0);
        return flags >= 0 && ::fcntl(fd, F_SETFL, flags | O_NONBLOCK) == 0;
    }

    void say(std::string_view s) const {
        if (log_) log_(s);
    }
    template <class... A>
    void sayf(const char* format, A... args) const {
        if (!log_) return;
        std::array<char, 256> buf{};
        const int n = std::snprintf(buf.data(), buf.size(), format, args...);
        if (n > 0) log_(std::string_view{buf.data(), static_cast<std::size_t>(n) < buf.size() ? static_cast<std::size_t>(n) : buf.size() - 1});
    }
    void log_errno(const char* what) const { sayf("%s: %s", what, std::strerror(errno)); }

    /// Steps the server by the real time since the last turn; at most 1 s
    /// (after the process was stopped, simulated time skips the pause
    /// instead of flooding the client with the SIPs it missed).
    void advance_time() {
        const auto now = clock::now();
        auto ns = std::chrono::duration_cast<std::chrono::nanoseconds>(now - last_).count();
        last_ = now;
        if (ns > 1'000'000'000) ns = 1'000'000'000;
        if (ns > 0) server_->step_ns(static_cast<std::int64_t>(ns));
    }

    static std::string describe(const sockaddr_storage& a) {
        std::array<char, INET6_ADDRSTRLEN> host{};
        unsigned port = 0;
        if (a.ss_family == AF_INET) {
            const auto* v4 = reinterpret_cast<const sockaddr_in*>(&a);
            ::inet_ntop(AF_INET, &v4->sin_addr, host.data(), host.size());
            port = ntohs(v4->sin_port);
        } else if (a.ss_family == AF_INET6) {
            const auto* v6 = reinterpret_cast<const sockaddr_in6*>(&a);
            ::inet_ntop(AF_INET6, &v6->sin6_addr, host.data(), host.size());
            port = ntohs(v6->sin6_port);
        }
        return std::string{host.data()} + ":" + std::to_string(port);
    }

    void accept_clients() {
        for (;;) {
            sockaddr_storage addr{};
            socklen_t len = sizeof addr;
            const int fd = ::accept4(listen_fd_, reinterpret_cast<sockaddr*>(&addr), &len, SOCK_CLOEXEC | SOCK_NONBLOCK);
            if (fd < 0) {
                if (errno != EAGAIN && errno != EWOULDBLOCK && errno != EINTR && errno != ECONNABORTED) log_errno("accept");
                return;
            }
            const std::string who = describe(addr);
            if (client_fd_ >= 0) {
                ::close(fd);
                sayf("refused %s: a client is connected already (%s)", who.c_str(), peer_.c_str());
                continue;
            }
            const int one = 1;
            ::setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
            client_fd_ = fd;
            peer_ = who;
            ++clients_;
            server_->disconnect();  // a fresh session
            server_->take_events();
            sayf("client connected from %s", peer_.c_str());
        }
    }

    void read_client() {
        std::array<std::uint8_t, 4096> buf{};
        for (;;) {
            const ssize_t n = ::recv(client_fd_, buf.data(), buf.size(), 0);
            if (n > 0) {
                server_->receive({buf.data(), static_cast<std::size_t>(n)});
                continue;
            }
            if (n == 0) {
                handle_events();
                drop_client("client disconnected");
                return;
            }
            if (errno == EAGAIN || errno == EWOULDBLOCK) return;
            if (errno == EINTR) continue;
            const std::string why = std::string{"client connection lost: "} + std::strerror(errno);
            handle_events();
            drop_client(why.c_str());
            return;
        }
    }

    void flush() {
        while (client_fd_ >= 0 && server_->pending() != 0) {
            const auto chunk = server_->peek();
            const ssize_t n = ::send(client_fd_, chunk.data(), chunk.size(), MSG_NOSIGNAL);
            if (n > 0) {
                server_->consume(static_cast<std::size_t>(n));
                continue;
            }
            if (n < 0 && errno == EINTR) continue;
            if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) break;
            const std::string why = std::string{"client connection lost: "} + std::strerror(errno);
            drop_client(why.c_str());
            return;
        }
        if (client_fd_ >= 0 && hang_up_ && server_->pending() == 0) drop_client("session closed: disconnecting the client");
    }

    /// Closes the client (if any), says why, and resets the session.
    void drop_client(const char* why) {
        if (client_fd_ < 0) return;
        ::close(client_fd_);
        client_fd_ = -1;
        hang_up_ = false;
        server_->disconnect();
        server_->take_events();
        if (why) sayf("%s (%s)", why, peer_.c_str());
        peer_.clear();
    }

    void handle_events() {
        namespace ev = server_event;
        const std::uint32_t e = server_->take_events();
        if (e == 0) return;
        const auto& b = server_->bot();
        if (e & ev::restart) say("handshake: out-of-order SYNC, starting again from SYNC0");
        if (opt_.verbose && (e & ev::sync0)) say("handshake: SYNC0 echoed");
        if (opt_.verbose && (e & ev::sync1)) say("handshake: SYNC1 echoed");
        if (e & ev::sync2) {
            sayf("handshake done: answered SYNC2 as %.*s / Pioneer / %.*s", static_cast<int>(server_->name().size()),
                 server_->name().data(), static_cast<int>(b.params().subclass.size()), b.params().subclass.data());
        }
        if (e & ev::opened) sayf("session open: a SIP every %.0f ms", server_->cycle() * 1000.0);
        if (e & ev::motors_on) say("motors enabled");
        if (e & ev::motors_off) say("motors disabled");
        if (opt_.verbose && (e & ev::config_sent)) say("CONFIG packet sent");
        if (e & ev::watchdog_expired) {
            sayf("watchdog: no packet for %.1f s, stopping the robot", server_->options().watchdog);
        }
        if (e & ev::watchdog_resumed) say("watchdog: packets again, resuming");
        if (e & ev::output_overflow) say("output queue full: dropped a packet (the client does not read)");
        if (e & ev::closed) {
            say("client sent CLOSE: session closed");
            hang_up_ = true;
        }
    }

    arcos_server* server_;
    tcp_options opt_;
    log_fn log_;
    int listen_fd_ = -1;
    int client_fd_ = -1;
    std::uint16_t port_ = 0;
    std::string peer_;
    std::uint64_t clients_ = 0;
    bool hang_up_ = false;
    clock::time_point last_ = clock::now();
};

}  // namespace borg::sim
