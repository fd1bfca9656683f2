// borg/body/fd_transport.hpp - what the serial port and the TCP client
// share: a non-blocking POSIX file descriptor, read and written without
// blocking, waited on with poll().
#pragma once

#include <fcntl.h>
#include <poll.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string_view>

#include "borg/body/transport.hpp"
#include "borg/time.hpp"

namespace borg::body::detail {

/// Milliseconds for poll(): at least 0, at most a day.
[[nodiscard]] inline int poll_ms(seconds s) noexcept {
    if (!(s > 0)) return 0;
    if (s > 86400) s = 86400;
    return static_cast<int>(std::ceil(s * 1000.0));
}

[[nodiscard]] inline bool set_nonblocking(int fd) noexcept {
    const int flags = ::fcntl(fd, F_GETFL, 0);
    return flags >= 0 && ::fcntl(fd, F_SETFL, flags | O_NONBLOCK) == 0;
}

/// An owned descriptor with the transport calls. `Ops` says how to read
/// and write it (read/write for a tty, recv/send for a socket).
template <class Ops>
class fd_transport {
public:
    fd_transport() noexcept = default;
    fd_transport(int fd, std::string_view description) noexcept : fd_(fd), description_(description) {}
    fd_transport(fd_transport&& o) noexcept : fd_(o.fd_), description_(o.description_), error_(o.error_) {
        o.fd_ = -1;
    }
    fd_transport& operator=(fd_transport&& o) noexcept {
        if (this != &o) {
            close_now();
            fd_ = o.fd_;
            description_ = o.description_;
            error_ = o.error_;
            o.fd_ = -1;
        }
        return *this;
    }
    fd_transport(const fd_transport&) = delete;
    fd_transport& operator=(const fd_transport&) = delete;
    ~fd_transport() { close_now(); }

    /// Up to n bytes that have arrived; 0 if none (or the link is gone: see is_open()).
    std::size_t read(std::uint8_t* out, std::size_t n) noexcept {
        if (fd_ < 0 || n == 0) return 0;
        for (;;) {
            const auto r = Ops::read(fd_, out, n);
            if (r > 0) return static_cast<std::size_t>(r);
            if (r == 0) {
                if constexpr (Ops::zero_is_eof) {
                    fail("the connection was closed by the peer");
                } else if constexpr (requires { Ops::hung_up(fd_); }) {
                    if (Ops::hung_up(fd_)) fail("the line hung up");
                }
                return 0;
            }
            if (errno == EINTR) continue;
            if (errno == EAGAIN || errno == EWOULDBLOCK) return 0;
            fail_errno();
            return 0;
        }
    }
    /// As many of the n bytes as the link takes now.
    std::size_t write(const std::uint8_t* data, std::size_t n) noexcept {
        if (fd_ < 0 || n == 0) return 0;
        for (;;) {
            const auto r = Ops::write(fd_, data, n);
            if (r >= 0) return static_cast<std::size_t>(r);
            if (errno == EINTR) continue;
            if (errno == EAGAIN || errno == EWOULDBLOCK) return 0;
            fail_errno();
            return 0;
        }
    }
    /// True if bytes (or a hang-up) arrived within `timeout`.
    bool wait_readable(seconds timeout) noexcept {
        if (fd_ < 0) return false;
        pollfd p{fd_, POLLIN, 0};
        const int r = ::poll(&p, 1, poll_ms(timeout));
        return r > 0;
    }
    void close() noexcept {
        if (fd_ >= 0) Ops::before_close(fd_);
        close_now();
        if (error_.empty()) error_.assign("closed");
    }

    [[nodiscard]] std::string_view describe() const noexcept { return description_; }
    [[nodiscard]] bool is_open() const noexcept { return fd_ >= 0; }
    [[nodiscard]] std::string_view last_error() const noexcept { return error_; }
    [[nodiscard]] int fd() const noexcept { return fd_; }

protected:
    /// Closes the descriptor at once (no goodbye): what reopening drops.
    void close_now() noexcept {
        if (fd_ >= 0) ::close(fd_);
        fd_ = -1;
    }
    /// Takes `fd` as the open descriptor (reopened), clearing the error.
    void adopt(int fd) noexcept {
        close_now();
        fd_ = fd;
        error_.clear();
    }
    void fail(std::string_view why) noexcept {
        error_.assign(why);
        close_now();
    }
    void fail_errno() noexcept { fail(std::strerror(errno)); }
    void fail_errno(int e) noexcept { fail(std::strerror(e)); }

private:

    int fd_ = -1;
    text<127> description_;
    error_text error_;
};

}  // namespace borg::body::detail
