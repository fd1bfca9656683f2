// borg/body/tcp_client.hpp - a TCP connection (to MobileSim / AMRISim, to
// pioneer-sim, to a robot's serial-to-network bridge) as a transport.
//
//   auto link = borg::body::tcp_client::connect("127.0.0.1", 8101, 3.0);
//   if (!link) die(link.error());   // "cannot connect to 127.0.0.1:8101: Connection refused"
//
// The connect waits at most `timeout` seconds; the socket then has
// TCP_NODELAY (ARCOS packets are small and the robot cycle is 100 ms) and
// never blocks. close() sends what is queued, tells the peer (shutdown),
// waits briefly for it to hang up, and closes. reopen() dials the address
// the first connect reached again, without blocking (a connection's
// reconnect policy calls it until it says open).
#pragma once

#include <netdb.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/socket.h>
#include <sys/types.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <string_view>

#include "borg/body/fd_transport.hpp"
#include "borg/body/transport.hpp"
#include "borg/time.hpp"

namespace borg::body {

namespace detail {
struct socket_ops {
    static constexpr bool zero_is_eof = true;
    static ssize_t read(int fd, std::uint8_t* out, std::size_t n) noexcept { return ::recv(fd, out, n, MSG_DONTWAIT); }
    static ssize_t write(int fd, const std::uint8_t* in, std::size_t n) noexcept {
        return ::send(fd, in, n, MSG_DONTWAIT | MSG_NOSIGNAL);
    }
    /// Closing a socket with unread bytes sends a reset, which may drop the
    /// last packets written (CLOSE): half-close, and read until the peer
    /// hangs up, for at most 0.3 s.
    static void before_close(int fd) noexcept {
        ::shutdown(fd, SHUT_WR);
        const auto until = std::chrono::steady_clock::now() + std::chrono::milliseconds(300);
        std::uint8_t sink[512];
        for (;;) {
            const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(until - std::chrono::steady_clock::now()).count();
            if (left <= 0) return;
            pollfd p{fd, POLLIN, 0};
            if (::poll(&p, 1, static_cast<int>(left)) <= 0) return;
            const ssize_t r = ::recv(fd, sink, sizeof sink, MSG_DONTWAIT);
            if (r == 0) return;
            if (r < 0 && errno != EINTR && errno != EAGAIN && errno != EWOULDBLOCK) return;
        }
    }
};
}  // namespace detail

class tcp_client : public detail::fd_transport<detail::socket_ops> {
public:
    static constexpr std::size_t max_host = 100;

    tcp_client() noexcept = default;

    /// Connects to host:port (a numeric address or a name), waiting at most `timeout` s.
    [[nodiscard]] static open_result<tcp_client> connect(std::string_view host, std::uint16_t port,
                                                         seconds timeout = 5.0) noexcept {
        error_text err;
        text<127> where;
        where.format("%.*s:%u", static_cast<int>(host.size() > max_host ? max_host : host.size()), host.data(),
                     static_cast<unsigned>(port));
        if (host.empty() || host.size() > max_host) {
            err.format("cannot connect to %s: the host name is empty or too long", where.c_str());
            return open_result<tcp_client>{err};
        }
        char chost[max_host + 1]{};
        std::memcpy(chost, host.data(), host.size());
        char cport[8]{};
        std::snprintf(cport, sizeof cport, "%u", static_cast<unsigned>(port));

        addrinfo hints{};
        hints.ai_family = AF_UNSPEC;
        hints.ai_socktype = SOCK_STREAM;
        hints.ai_flags = AI_NUMERICSERV;
        addrinfo* found = nullptr;
        if (const int rc = ::getaddrinfo(chost, cport, &hints, &found); rc != 0 || !found) {
            err.format("cannot connect to %s: %s", where.c_str(), rc != 0 ? ::gai_strerror(rc) : "no address");
            return open_result<tcp_client>{err};
        }
        const auto start = std::chrono::steady_clock::now();
        const auto deadline = start + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                          std::chrono::duration<double>(timeout > 0 ? timeout : 0.0));
        int last_errno = ECONNREFUSED;
        bool timed_out = false;
        int fd = -1;
        sockaddr_storage reached{};
        socklen_t reached_size = 0;
        for (addrinfo* a = found; a && fd < 0; a = a->ai_next) {
            const int s = ::socket(a->ai_family, a->ai_socktype | SOCK_CLOEXEC | SOCK_NONBLOCK, a->ai_protocol);
            if (s < 0) {
                last_errno = errno;
                continue;
            }
            int rc = ::connect(s, a->ai_addr, a->ai_addrlen);
            if (rc != 0 && (errno == EINPROGRESS || errno == EINTR)) {
                for (;;) {
                    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
                                          deadline - std::chrono::steady_clock::now())
                                          .count();
                    if (left <= 0) {
                        timed_out = true;
                        break;
                    }
                    pollfd p{s, POLLOUT, 0};
                    const int pr = ::poll(&p, 1, static_cast<int>(left));
                    if (pr < 0 && errno == EINTR) continue;
                    if (pr <= 0) {
                        timed_out = pr == 0;
                        if (pr < 0) last_errno = errno;
                        break;
                    }
                    int so_error = 0;
                    socklen_t len = sizeof so_error;
                    ::getsockopt(s, SOL_SOCKET, SO_ERROR, &so_error, &len);
                    rc = so_error == 0 ? 0 : -1;
                    if (so_error != 0) last_errno = so_error;
                    timed_out = false;
                    break;
                }
            } else if (rc != 0) {
                last_errno = errno;
            }
            if (rc == 0) {
                fd = s;
                if (a->ai_addrlen <= sizeof reached) {
                    std::memcpy(&reached, a->ai_addr, a->ai_addrlen);
                    reached_size = a->ai_addrlen;
                }
            } else {
                ::close(s);
            }
            if (timed_out) break;
        }
        ::freeaddrinfo(found);
        if (fd < 0) {
            if (timed_out) {
                err.format("cannot connect to %s: no answer within %.1f s", where.c_str(), timeout);
            } else {
                err.format("cannot connect to %s: %s", where.c_str(), std::strerror(last_errno));
            }
            return open_result<tcp_client>{err};
        }
        no_delay(fd);
        return open_result<tcp_client>{tcp_client{fd, where, reached, reached_size}};
    }

    tcp_client(tcp_client&& o) noexcept
        : fd_transport(std::move(o)), address_(o.address_), address_size_(o.address_size_), dialing_(o.dialing_) {
        o.dialing_ = -1;
    }
    tcp_client& operator=(tcp_client&& o) noexcept {
        if (this != &o) {
            stop_dialing();
            fd_transport::operator=(std::move(o));
            address_ = o.address_;
            address_size_ = o.address_size_;
            dialing_ = o.dialing_;
            o.dialing_ = -1;
        }
        return *this;
    }
    ~tcp_client() { stop_dialing(); }

    /// Drops the connection (if any) and dials the same address again,
    /// without blocking: in_progress until the peer answers.
    reopen_result reopen() noexcept {
        if (address_size_ == 0) {
            fail("no address to dial again");
            return reopen_result::failed;
        }
        if (dialing_ < 0) {
            close_now();
            const int s = ::socket(address_.ss_family, SOCK_STREAM | SOCK_CLOEXEC | SOCK_NONBLOCK, 0);
            if (s < 0) {
                fail_errno();
                return reopen_result::failed;
            }
            if (::connect(s, reinterpret_cast<const sockaddr*>(&address_), address_size_) == 0) return opened(s);
            if (errno != EINPROGRESS && errno != EINTR) {
                const int e = errno;
                ::close(s);
                fail_errno(e);
                return reopen_result::failed;
            }
            dialing_ = s;
        }
        pollfd p{dialing_, POLLOUT, 0};
        if (::poll(&p, 1, 0) <= 0) return reopen_result::in_progress;
        int so_error = 0;
        socklen_t len = sizeof so_error;
        ::getsockopt(dialing_, SOL_SOCKET, SO_ERROR, &so_error, &len);
        const int s = dialing_;
        dialing_ = -1;
        if (so_error != 0) {
            ::close(s);
            fail_errno(so_error);
            return reopen_result::failed;
        }
        return opened(s);
    }

private:
    tcp_client(int fd, std::string_view where, const sockaddr_storage& a, socklen_t n) noexcept
        : fd_transport(fd, where), address_(a), address_size_(n) {}

    static void no_delay(int fd) noexcept {
        const int one = 1;
        ::setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
    }
    reopen_result opened(int fd) noexcept {
        no_delay(fd);
        adopt(fd);
        return reopen_result::open;
    }
    void stop_dialing() noexcept {
        if (dialing_ >= 0) ::close(dialing_);
        dialing_ = -1;
    }

    sockaddr_storage address_{};
    socklen_t address_size_ = 0;
    int dialing_ = -1;  // a connect under way
};

static_assert(reopenable_transport<tcp_client>);

static_assert(waitable_transport<tcp_client>);

}  // namespace borg::body
