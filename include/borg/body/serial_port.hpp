// borg/body/serial_port.hpp - a serial port (termios, raw, 8N1) as a transport.
//
//   auto port = borg::body::serial_port::open("/dev/ttyUSB0", 9600);
//   if (!port) die(port.error());   // "cannot open /dev/ttyUSB0: No such file or directory"
//
// Raw mode: no echo, no line editing, no translation of CR/LF, no software
// or hardware flow control, the modem lines ignored (CLOCAL), 8 data bits,
// no parity, one stop bit. Reads and writes never block. Baud rates: 9600,
// 19200, 38400, 57600, 115200 (the ones ARCOS's HOSTBAUD knows), and 1200,
// 2400, 4800, 230400 for other devices. Pioneers start at 9600. A line that
// hangs up (the other side of a pseudo-terminal closed, a USB adapter
// unplugged) closes the transport at the next read.
#pragma once

#include <fcntl.h>
#include <poll.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string_view>

#include "borg/body/fd_transport.hpp"
#include "borg/body/transport.hpp"

namespace borg::body {

namespace detail {
struct tty_ops {
    static constexpr bool zero_is_eof = false;  // a tty with VMIN 0 says "nothing now" with 0
    static ssize_t read(int fd, std::uint8_t* out, std::size_t n) noexcept { return ::read(fd, out, n); }
    /// After a read of 0: whether the line hung up (a pseudo-terminal's other
    /// side closed, a USB adapter unplugged) rather than having nothing now.
    static bool hung_up(int fd) noexcept {
        pollfd p{fd, POLLIN, 0};
        return ::poll(&p, 1, 0) > 0 && (p.revents & (POLLHUP | POLLERR | POLLNVAL)) != 0;
    }
    static ssize_t write(int fd, const std::uint8_t* in, std::size_t n) noexcept { return ::write(fd, in, n); }
    static void before_close(int fd) noexcept {
        // Let what was written go out, but never wait long for it.
        (void)fd;
    }
};

[[nodiscard]] constexpr speed_t baud_constant(int baud) noexcept {
    switch (baud) {
        case 1200: return B1200;
        case 2400: return B2400;
        case 4800: return B4800;
        case 9600: return B9600;
        case 19200: return B19200;
        case 38400: return B38400;
        case 57600: return B57600;
        case 115200: return B115200;
        case 230400: return B230400;
        default: return B0;
    }
}
}  // namespace detail

class serial_port : public detail::fd_transport<detail::tty_ops> {
public:
    static constexpr std::size_t max_path = 127;

    serial_port() noexcept = default;

    /// Whether `baud` is a rate open() accepts.
    [[nodiscard]] static constexpr bool supported_baud(int baud) noexcept {
        return detail::baud_constant(baud) != B0;
    }

    /// Opens `path` at `baud` in raw mode.
    [[nodiscard]] static open_result<serial_port> open(std::string_view path, int baud = 9600) noexcept {
        error_text err;
        if (path.empty() || path.size() > max_path) {
            err.format("cannot open %.*s: the path is empty or longer than %zu characters",
                       static_cast<int>(path.size() > max_path ? max_path : path.size()), path.data(), max_path);
            return open_result<serial_port>{err};
        }
        char cpath[max_path + 1]{};
        std::memcpy(cpath, path.data(), path.size());
        const speed_t speed = detail::baud_constant(baud);
        if (speed == B0) {
            err.format("cannot open %s: unsupported baud rate %d (use 9600, 19200, 38400, 57600 or 115200)", cpath,
                       baud);
            return open_result<serial_port>{err};
        }
        const int fd = ::open(cpath, O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
        if (fd < 0) {
            err.format("cannot open %s: %s", cpath, std::strerror(errno));
            return open_result<serial_port>{err};
        }
        termios tio{};
        if (::tcgetattr(fd, &tio) != 0) {
            err.format("cannot open %s: not a serial port (%s)", cpath, std::strerror(errno));
            ::close(fd);
            return open_result<serial_port>{err};
        }
        ::cfmakeraw(&tio);
        tio.c_cflag &= ~static_cast<tcflag_t>(CSIZE | PARENB | CSTOPB | CRTSCTS);
        tio.c_cflag |= CS8 | CLOCAL | CREAD;
        tio.c_iflag &= ~static_cast<tcflag_t>(IXON | IXOFF | IXANY);
        tio.c_cc[VMIN] = 0;
        tio.c_cc[VTIME] = 0;
        if (::cfsetispeed(&tio, speed) != 0 || ::cfsetospeed(&tio, speed) != 0 ||
            ::tcsetattr(fd, TCSANOW, &tio) != 0) {
            err.format("cannot open %s: cannot set %d baud, raw mode (%s)", cpath, baud, std::strerror(errno));
            ::close(fd);
            return open_result<serial_port>{err};
        }
        ::tcflush(fd, TCIOFLUSH);
        return open_result<serial_port>{serial_port{fd, path, baud}};
    }

    [[nodiscard]] int baud() const noexcept { return baud_; }

    /// Closes the port (if open) and opens the same path at the same rate
    /// again (a USB adapter plugged back in): open or failed, at once.
    reopen_result reopen() noexcept {
        const text<max_path> path{describe()};
        close_now();
        auto again = open(path.view(), baud_);
        if (!again) {
            fail(again.error().view());
            return reopen_result::failed;
        }
        *this = std::move(*again);
        return reopen_result::open;
    }

private:
    serial_port(int fd, std::string_view path, int baud) noexcept : fd_transport(fd, path), baud_(baud) {}

    int baud_ = 0;
};

static_assert(waitable_transport<serial_port>);
static_assert(reopenable_transport<serial_port>);

}  // namespace borg::body
