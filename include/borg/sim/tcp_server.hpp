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
// up, or sends CLOSE, after which the server hangs up as AMRISim does, or
// is dropped by a timeout) the next one is accepted and starts a fresh
// session. The client is served by an fd_session (fd_session.hpp): the
// handshake, idle and output timeouts (tcp_options::session; 5, 10 and 3 s)
// drop a client that connects and says nothing, sends its handshake a byte
// at a time, stops sending packets or stops reading, so no client can hold
// the slot; each turn reads a bounded amount, so a flood cannot delay the
// SIPs; a freeze of the process skips simulated time. The loop polls the
// sockets, waking at least at every SIP cycle and at the next timeout, and
// advances the server by the time that really passed (a monotonic clock,
// or set_clock()'s), so SIPs go out every cycle. Sockets are
// non-blocking, the client's send buffer small (8 KiB asked: ARCOS needs
// little, and a client that does not read is found sooner); bytes the
// client does not take wait in the server's output queue. Port 0 picks a
// free port (see port()).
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

#include "borg/sim/fd_session.hpp"
#include "borg/sim/server.hpp"
#include "borg/time.hpp"

namespace borg::sim {

struct tcp_options {
    std::string bind = "127.0.0.1";  // a numeric IPv4 or IPv6 address, or "localhost"
    std::uint16_t port = 8101;       // 0: any free port
    bool verbose = false;            // log every handshake step (sets session.verbose)
    session_options session{};       // timeouts, noise, SIP log
};

class tcp_server {
public:
    using log_fn = std::function<void(std::string_view)>;
    using clock = fd_session::clock;
    using clock_fn = std::function<clock::time_point()>;
    static constexpr int send_buffer = 8192;       // asked for the client's socket (SO_SNDBUF)
    static constexpr int max_accepts_per_turn = 16;

    tcp_server(arcos_server& server, tcp_options options = {})
        : server_(&server), opt_(std::move(options)), session_(server, session_of(opt_)) {}
    ~tcp_server() {
        session_.detach(nullptr);
        if (listen_fd_ >= 0) ::close(listen_fd_);
    }
    tcp_server(const tcp_server&) = delete;
    tcp_server& operator=(const tcp_server&) = delete;

    /// Where messages go (client connected, handshake, disconnected, ...).
    void set_log(log_fn fn) { session_.set_log(std::move(fn)); }
    /// The clock the loop reads (steady_clock by default); a test may fake
    /// a jump with it.
    void set_clock(clock_fn fn) { clock_ = std::move(fn); }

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
        session_.advance(now());
        return true;
    }

    /// The port listened on (after start()).
    [[nodiscard]] std::uint16_t port() const noexcept { return port_; }
    [[nodiscard]] const std::string& bind_address() const noexcept { return opt_.bind; }
    [[nodiscard]] bool has_client() const noexcept { return session_.attached(); }
    /// Clients accepted so far.
    [[nodiscard]] std::uint64_t clients() const noexcept { return clients_; }
    [[nodiscard]] const fd_session& session() const noexcept { return session_; }

    /// Serves until `stop` is true (checked at least every cycle, and when
    /// a signal interrupts the wait), or a fault cut the link
    /// (server_options::fault; the session said what it cut).
    void run(const std::atomic<bool>& stop) {
        while (!stop.load(std::memory_order_relaxed) && session_.link_cuts() == 0) run_once(0.25);
        session_.detach("server stopping: disconnecting the client");
    }

    /// One turn: waits for a socket, the next SIP or the next timeout (at
    /// most max_wait s), advances the server by the real time that passed,
    /// reads (a bounded amount), accepts, writes, applies the timeouts.
    void run_once(seconds max_wait) {
        if (listen_fd_ < 0) return;
        double wait = server_->until_next_cycle();
        if (max_wait < wait) wait = max_wait;
        if (const double d = session_.until_deadline(); d < wait) wait = d;
        const int timeout_ms = wait <= 0 ? 0 : static_cast<int>(wait * 1000.0 + 0.999);
        std::array<pollfd, 2> fds{};
        fds[0] = {listen_fd_, POLLIN, 0};
        nfds_t n = 1;
        if (session_.attached()) {
            fds[1] = {session_.fd(), session_.poll_events(), 0};
            n = 2;
        }
        const int r = ::poll(fds.data(), n, timeout_ms);
        session_.advance(now());
        if (r < 0) {
            if (errno != EINTR) log_errno("poll");
            return;
        }
        if (n == 2) session_.on_poll(fds[1].revents);
        if (fds[0].revents & POLLIN) accept_clients();
        session_.finish_turn();
    }

private:
    static session_options session_of(const tcp_options& o) {
        session_options s = o.session;
        s.verbose = s.verbose || o.verbose;
        return s;
    }

    [[nodiscard]] clock::time_point now() const { return clock_ ? clock_() : clock::now(); }

    static bool set_nonblocking(int fd) noexcept {
        const int flags = ::fcntl(fd, F_GETFL, 0);
        return flags >= 0 && ::fcntl(fd, F_SETFL, flags | O_NONBLOCK) == 0;
    }

    void log_errno(const char* what) const { session_.sayf("%s: %s", what, std::strerror(errno)); }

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

    /// Accepts what waits (a bounded number per turn): the first becomes
    /// the client, the others are refused.
    void accept_clients() {
        for (int i = 0; i != max_accepts_per_turn; ++i) {
            sockaddr_storage addr{};
            socklen_t len = sizeof addr;
            const int fd = ::accept4(listen_fd_, reinterpret_cast<sockaddr*>(&addr), &len, SOCK_CLOEXEC | SOCK_NONBLOCK);
            if (fd < 0) {
                if (errno != EAGAIN && errno != EWOULDBLOCK && errno != EINTR && errno != ECONNABORTED) log_errno("accept");
                return;
            }
            const std::string who = describe(addr);
            if (session_.attached()) {
                ::close(fd);
                const std::string current{session_.who()};
                session_.sayf("refused %s: a client is connected already (%s)", who.c_str(), current.c_str());
                continue;
            }
            const int one = 1;
            ::setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
            const int sndbuf = send_buffer;
            ::setsockopt(fd, SOL_SOCKET, SO_SNDBUF, &sndbuf, sizeof sndbuf);
            ++clients_;
            session_.attach(fd, fd_kind::socket, who);
            session_.sayf("client connected from %s", who.c_str());
        }
    }

    arcos_server* server_;
    tcp_options opt_;
    fd_session session_;
    clock_fn clock_;
    int listen_fd_ = -1;
    std::uint16_t port_ = 0;
    std::uint64_t clients_ = 0;
};

}  // namespace borg::sim
