// borg/sim/pty_server.hpp - serves a simulated robot's ARCOS over a
// pseudo-terminal, as a Pioneer on a serial port does, on real time.
//
//   borg::sim::pty_server pty{srv, {.path = "/tmp/pioneer"}};
//   std::string err;
//   if (!pty.start(err)) die(err);     // "/tmp/pioneer exists and is not a symlink: not replacing it"
//   std::atomic<bool> stop{false};
//   pty.run(stop);                     // until stop becomes true; the symlink is removed
//
//   auto port = borg::body::serial_port::open("/tmp/pioneer", 9600);   // the client
//
// start() opens a pty pair (posix_openpt, grantpt, unlockpt), puts it in
// raw mode, and makes `path` a symlink to the slave device (/dev/pts/N),
// replacing a symlink left there but never any other file. One client at
// a time: a session starts when a client opens the slave, and ends when it
// closes it (the master then reads EIO and polls POLLHUP); the next open
// starts a fresh session. (A pty, like a serial port, lets a second
// process open it too; their bytes would mix, as they would on a real
// robot's port.) The session is an fd_session (fd_session.hpp) with the
// same timeouts as over TCP; CLOSE keeps the port open, so the handshake
// timeout starts again there. A client dropped by a timeout cannot be
// made to close its end: the server points the symlink at a new pty,
// saying so ("serving on pty /dev/pts/M (PATH)"), and then closes the old
// one (its client reads EIO). Between sessions the server checks for a
// client every 20 ms, so a client that closes and another that opens
// within that time share one session (borg's and ARIA's clients send
// CLOSE before they close, which leaves it fresh).
//
// Like tcp_server.hpp this is the POSIX side of the simulator: it throws
// nothing; it allocates (the paths, the log callback).
#pragma once

#include <fcntl.h>
#include <poll.h>
#include <stdlib.h>
#include <sys/stat.h>
#include <termios.h>
#include <unistd.h>

#include <array>
#include <atomic>
#include <cerrno>
#include <cstring>
#include <functional>
#include <string>
#include <string_view>

#include "borg/sim/fd_session.hpp"
#include "borg/sim/server.hpp"
#include "borg/time.hpp"

namespace borg::sim {

struct pty_options {
    std::string path;             // where the symlink to the slave device goes
    bool verbose = false;         // log every handshake step (sets session.verbose)
    session_options session{};    // timeouts, noise, SIP log
};

class pty_server {
public:
    using log_fn = std::function<void(std::string_view)>;
    using clock = fd_session::clock;
    using clock_fn = std::function<clock::time_point()>;
    static constexpr seconds client_check = 0.02;  // between sessions: how often to look for a client

    pty_server(arcos_server& server, pty_options options)
        : server_(&server), opt_(std::move(options)), session_(server, session_of(opt_)) {}
    ~pty_server() { close(); }
    pty_server(const pty_server&) = delete;
    pty_server& operator=(const pty_server&) = delete;

    void set_log(log_fn fn) { session_.set_log(std::move(fn)); }
    void set_clock(clock_fn fn) { clock_ = std::move(fn); }

    /// Opens the pty and makes the symlink. False, with the reason in `error`.
    bool start(std::string& error) {
        if (opt_.path.empty()) {
            error = "the pty path is empty";
            return false;
        }
        if (!check_path(error) || !open_pty(error)) return false;
        if (!link_path(error)) {
            close_master();
            return false;
        }
        session_.advance(now());
        session_.sayf("serving on pty %s (%s)", device_.c_str(), opt_.path.c_str());
        return true;
    }

    /// The slave device (/dev/pts/N) now served, and the symlink's path.
    [[nodiscard]] const std::string& device() const noexcept { return device_; }
    [[nodiscard]] const std::string& path() const noexcept { return opt_.path; }
    [[nodiscard]] bool serving() const noexcept { return master_ >= 0; }
    [[nodiscard]] bool has_client() const noexcept { return session_.attached(); }
    /// Sessions begun (client opens seen) so far.
    [[nodiscard]] std::uint64_t clients() const noexcept { return clients_; }
    /// Times the pty was replaced after a client was dropped.
    [[nodiscard]] std::uint64_t replacements() const noexcept { return replacements_; }
    [[nodiscard]] const fd_session& session() const noexcept { return session_; }

    /// Serves until `stop` is true, or the pty cannot be replaced (then
    /// serving() is false, and the log said why), or a fault cut the link
    /// (server_options::fault; the session said what it cut).
    void run(const std::atomic<bool>& stop) {
        while (!stop.load(std::memory_order_relaxed) && master_ >= 0 && session_.link_cuts() == 0) run_once(0.25);
        session_.detach("server stopping: the session ends");
    }

    /// One turn: looks for a client (between sessions), waits for the pty,
    /// the next SIP or timeout (at most max_wait s), advances the server,
    /// reads, writes, applies the timeouts.
    void run_once(seconds max_wait) {
        if (master_ < 0) return;
        if (!session_.attached() && client_present()) {
            ++clients_;
            session_.attach(master_, fd_kind::tty, opt_.path);
            session_.sayf("client opened %s (%s)", opt_.path.c_str(), device_.c_str());
        }
        double wait = server_->until_next_cycle();
        if (max_wait < wait) wait = max_wait;
        if (const double d = session_.until_deadline(); d < wait) wait = d;
        const bool attached = session_.attached();
        if (!attached && client_check < wait) wait = client_check;
        const int timeout_ms = wait <= 0 ? 0 : static_cast<int>(wait * 1000.0 + 0.999);
        // Between sessions the master polls POLLHUP all the time: it is
        // left out (fd -1), and the poll only waits.
        pollfd p{attached ? master_ : -1, attached ? session_.poll_events() : short{0}, 0};
        const int r = ::poll(&p, 1, timeout_ms);
        session_.advance(now());
        if (r < 0) {
            if (errno != EINTR) session_.sayf("poll: %s", std::strerror(errno));
            return;
        }
        if (attached) session_.on_poll(p.revents);
        session_.finish_turn();
        if (session_.take_forced_drop()) replace();
    }

    /// Ends the session, closes the pty, removes the symlink (if it is still ours).
    void close() {
        session_.detach(nullptr);
        close_master();
        if (linked_ && points_to_device()) {
            if (::unlink(opt_.path.c_str()) == 0) session_.sayf("removed the symlink %s", opt_.path.c_str());
        }
        linked_ = false;
    }

private:
    static session_options session_of(const pty_options& o) {
        session_options s = o.session;
        s.verbose = s.verbose || o.verbose;
        return s;
    }
    [[nodiscard]] clock::time_point now() const { return clock_ ? clock_() : clock::now(); }

    /// No client while the master polls POLLHUP (the slave is not open).
    [[nodiscard]] bool client_present() const noexcept {
        pollfd p{master_, 0, 0};
        return ::poll(&p, 1, 0) >= 0 && (p.revents & POLLHUP) == 0;
    }

    bool check_path(std::string& error) const {
        struct stat st{};
        if (::lstat(opt_.path.c_str(), &st) == 0) {
            if (!S_ISLNK(st.st_mode)) {
                error = opt_.path + " exists and is not a symlink: not replacing it";
                return false;
            }
            return true;
        }
        if (errno != ENOENT) {
            error = "cannot use " + opt_.path + ": " + std::strerror(errno);
            return false;
        }
        return true;
    }

    bool open_pty(std::string& error) {
        const int m = ::posix_openpt(O_RDWR | O_NOCTTY);
        if (m < 0) {
            error = std::string{"cannot open a pseudo-terminal: "} + std::strerror(errno);
            return false;
        }
        std::array<char, 128> name{};
        if (::grantpt(m) != 0 || ::unlockpt(m) != 0 || ::ptsname_r(m, name.data(), name.size()) != 0) {
            error = std::string{"cannot set up a pseudo-terminal: "} + std::strerror(errno);
            ::close(m);
            return false;
        }
        const int flags = ::fcntl(m, F_GETFL, 0);
        ::fcntl(m, F_SETFD, FD_CLOEXEC);
        if (flags < 0 || ::fcntl(m, F_SETFL, flags | O_NONBLOCK) != 0) {
            error = std::string{"cannot make the pseudo-terminal non-blocking: "} + std::strerror(errno);
            ::close(m);
            return false;
        }
        // Raw mode, set on the slave; closing it again leaves the master
        // polling POLLHUP until a client opens the slave.
        const int s = ::open(name.data(), O_RDWR | O_NOCTTY | O_CLOEXEC);
        termios tio{};
        if (s < 0 || ::tcgetattr(s, &tio) != 0) {
            error = std::string{"cannot open "} + name.data() + ": " + std::strerror(errno);
            if (s >= 0) ::close(s);
            ::close(m);
            return false;
        }
        ::cfmakeraw(&tio);
        tio.c_cflag |= CLOCAL | CREAD;
        tio.c_cc[VMIN] = 0;
        tio.c_cc[VTIME] = 0;
        ::cfsetispeed(&tio, B9600);
        ::cfsetospeed(&tio, B9600);
        if (::tcsetattr(s, TCSANOW, &tio) != 0) {
            error = std::string{"cannot put "} + name.data() + " in raw mode: " + std::strerror(errno);
            ::close(s);
            ::close(m);
            return false;
        }
        ::close(s);
        master_ = m;
        device_ = name.data();
        return true;
    }

    /// path -> device_, replacing a symlink atomically (a temporary link renamed over it).
    bool link_path(std::string& error) {
        if (!check_path(error)) return false;
        const std::string tmp = opt_.path + ".new-" + std::to_string(::getpid());
        ::unlink(tmp.c_str());
        if (::symlink(device_.c_str(), tmp.c_str()) != 0) {
            error = "cannot create the symlink " + opt_.path + ": " + std::strerror(errno);
            return false;
        }
        if (::rename(tmp.c_str(), opt_.path.c_str()) != 0) {
            error = "cannot create the symlink " + opt_.path + ": " + std::strerror(errno);
            ::unlink(tmp.c_str());
            return false;
        }
        linked_ = true;
        return true;
    }

    [[nodiscard]] bool points_to_device() const {
        std::array<char, 256> target{};
        const ssize_t n = ::readlink(opt_.path.c_str(), target.data(), target.size() - 1);
        return n > 0 && std::string_view{target.data(), static_cast<std::size_t>(n)} == device_;
    }

    void close_master() noexcept {
        if (master_ >= 0) ::close(master_);
        master_ = -1;
    }

    /// After a drop: a new pty behind the same symlink, then the old one
    /// closed (its client reads EIO, and PATH already leads to the new one).
    void replace() {
        const int old = master_;
        master_ = -1;
        ++replacements_;
        std::string error;
        const bool ok = open_pty(error) && link_path(error);
        if (old >= 0) ::close(old);
        if (!ok) {
            session_.sayf("cannot serve a new pty after the drop: %s; stopping", error.c_str());
            close_master();
            return;
        }
        session_.sayf("serving on pty %s (%s)", device_.c_str(), opt_.path.c_str());
    }

    arcos_server* server_;
    pty_options opt_;
    fd_session session_;
    clock_fn clock_;
    int master_ = -1;
    std::string device_;
    bool linked_ = false;
    std::uint64_t clients_ = 0;
    std::uint64_t replacements_ = 0;
};

}  // namespace borg::sim
