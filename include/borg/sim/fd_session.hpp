// borg/sim/fd_session.hpp - one client of the simulated robot on a
// non-blocking file descriptor (a TCP socket or a pty master), on real
// time, guarded against clients that misbehave. tcp_server.hpp and
// pty_server.hpp are built on it.
//
//   borg::sim::fd_session s{srv, {.handshake_timeout = 5, .idle_timeout = 10, .output_timeout = 3}};
//   s.set_log([](std::string_view line) { puts(line); });
//   s.advance(clock::now());                           // the first call sets the time base
//   s.attach(fd, borg::sim::fd_kind::socket, "127.0.0.1:5555");
//   for (;;) {                                          // the owner's loop
//       poll({s.fd(), s.poll_events()}, min(srv.until_next_cycle(), s.until_deadline()));
//       s.advance(clock::now());                        // the robot moves, SIPs fall due
//       s.on_poll(revents);                             // reads (a bounded amount)
//       s.finish_turn();                                // events logged, output sent, timeouts
//   }
//
// The rules:
// - Handshake timeout: a client that has not opened a session (OPEN) that
//   long after it arrived is dropped (a silent client, or a slow one that
//   sends its handshake a byte at a time). On a tty the timer also starts
//   again at CLOSE, since the port stays open.
// - Idle timeout: in a session, no complete packet from the client that
//   long drops it. The robot's own watchdog (server_options::watchdog, 2 s),
//   which only stops the motors and keeps the session, is separate and
//   shorter.
// - Output timeout: output that has not been drained (everything queued
//   handed to the kernel) for that long drops the client. The kernel's
//   buffers take what they can first; the time counts from when they are
//   full. Packets that did not fit meanwhile are counted, not logged one by
//   one: each episode is one line, with the count, when it ends (the client
//   read again, or was dropped).
// - Each turn reads at most max_read bytes, so a client that floods the
//   server cannot hold it up: the SIPs keep their cycle.
// - Time: each turn advances the server by the real time since the last.
//   A gap longer than max_pause (the process was stopped, SIGSTOP) is a
//   freeze: the server is advanced by one SIP cycle only (no catch-up burst
//   of SIPs, no giant simulation step), the timeouts skip the pause too,
//   and one line says so ("resumed after 3.0 s: simulation time skipped").
// - Noise: noise_out and noise_in (0..1) replace each byte sent or
//   received (before decoding) by a random one with that probability
//   (byte_noise, seeded by noise_seed; the sequence starts again for each
//   client, so a run is reproducible).
// - log_sips: one line per SIP queued, "-> SIP <n>", n counting from 1 in
//   each session.
// - A fault's cut (server_options::fault: the server raised link_cut and
//   queues nothing more): at the end of that turn what was queued before the
//   cut is handed to the kernel, the connection is closed (a pty is replaced,
//   as after a drop), and one line says what was cut and when ("fault: cut
//   the link mid-SIP 50: its first 41 of 82 bytes sent, ..."); link_cuts()
//   counts them.
// A timeout of 0 never fires. Drops, disconnections and protocol events
// are logged once each through the log callback.
//
// Like tcp_server.hpp this is the POSIX side of the simulator: it throws
// nothing; it allocates only for the log callback (std::function).
#pragma once

#include <poll.h>
#include <sys/socket.h>
#include <sys/types.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <functional>
#include <string_view>

#include "borg/sim/noise.hpp"
#include "borg/sim/server.hpp"
#include "borg/time.hpp"

namespace borg::sim {

struct session_options {
    seconds handshake_timeout = 5.0;  // connected this long without OPEN: dropped (0: never)
    seconds idle_timeout = 10.0;      // in a session, no complete packet this long: dropped (0: never)
    seconds output_timeout = 3.0;     // output not drained this long: dropped (0: never)
    seconds max_pause = 1.0;          // a longer gap between turns is a freeze (see above)
    std::size_t max_read = 16384;     // bytes read from the client per turn, at most
    bool verbose = false;             // log every handshake step
    bool log_sips = false;            // log "-> SIP <n>" for every SIP
    double noise_out = 0.0;           // probability that a byte sent is replaced (0..1)
    double noise_in = 0.0;            // probability that a byte received is replaced (0..1)
    std::uint64_t noise_seed = 1;
};

/// How the descriptor is read and written: recv/send (a hang-up reads 0)
/// or read/write on a pty master (a hang-up reads EIO).
enum class fd_kind : std::uint8_t { socket, tty };

class fd_session {
public:
    using clock = std::chrono::steady_clock;
    using log_fn = std::function<void(std::string_view)>;
    static constexpr std::size_t stage_size = 4096;

    explicit fd_session(arcos_server& server, const session_options& o = {}) noexcept
        : server_(&server),
          opt_(o),
          noise_out_(o.noise_out, o.noise_seed),
          noise_in_(o.noise_in, o.noise_seed ^ 0x5DEECE66Dull) {
        handshake_ns_ = to_ns(o.handshake_timeout);
        idle_ns_ = to_ns(o.idle_timeout);
        output_ns_ = to_ns(o.output_timeout);
        max_pause_ns_ = to_ns(o.max_pause);
        if (max_pause_ns_ <= 0) max_pause_ns_ = 1'000'000'000;
        if (opt_.max_read == 0) opt_.max_read = 1;
    }
    ~fd_session() { detach(nullptr); }
    fd_session(const fd_session&) = delete;
    fd_session& operator=(const fd_session&) = delete;

    void set_log(log_fn fn) { log_ = std::move(fn); }
    void say(std::string_view s) const {
        if (log_) log_(s);
    }
    template <class... A>
    void sayf(const char* format, A... args) const {
        if (!log_) return;
        std::array<char, 320> buf{};
        const int n = std::snprintf(buf.data(), buf.size(), format, args...);
        if (n > 0) log_(std::string_view{buf.data(), static_cast<std::size_t>(n) < buf.size() ? static_cast<std::size_t>(n) : buf.size() - 1});
    }

    [[nodiscard]] const session_options& options() const noexcept { return opt_; }
    [[nodiscard]] arcos_server& server() noexcept { return *server_; }

    // ------------------------------------------------------------ time

    /// Real time passes: the server is stepped by the time since the last
    /// call (the first call only sets the base), a freeze capped.
    void advance(clock::time_point now) noexcept {
        if (!started_) {
            started_ = true;
            last_ = now;
            return;
        }
        std::int64_t ns = std::chrono::duration_cast<std::chrono::nanoseconds>(now - last_).count();
        last_ = now;
        if (ns <= 0) return;
        if (ns > max_pause_ns_) {
            const std::int64_t step = static_cast<std::int64_t>(server_->cycle() * 1e9);
            ++freezes_;
            sayf("resumed after %.1f s: simulation time skipped (the robot ran %.3f s of it)",
                 static_cast<double>(ns) / 1e9, static_cast<double>(step) / 1e9);
            ns = step;
        }
        loop_ns_ += ns;
        const server_stats& st = server_->stats();
        if (st.sessions != sessions_seen_) {
            sessions_seen_ = st.sessions;
            sip_base_ = st.sips;
        }
        const std::uint64_t before = st.sips;
        server_->step_ns(ns);
        if (opt_.log_sips) {
            for (std::uint64_t n = before + 1; n <= server_->stats().sips; ++n) {
                sayf("-> SIP %llu", static_cast<unsigned long long>(n - sip_base_));
            }
        }
    }
    /// The session's clock: real time since the first advance(), freezes skipped; ns.
    [[nodiscard]] std::int64_t loop_ns() const noexcept { return loop_ns_; }
    /// Freezes seen (gaps longer than max_pause).
    [[nodiscard]] std::uint64_t freezes() const noexcept { return freezes_; }

    /// Seconds until the next timeout falls due (1 s if none is armed), for
    /// the owner's wait.
    [[nodiscard]] seconds until_deadline() const noexcept {
        std::int64_t left = 1'000'000'000;
        const auto take = [&](std::int64_t from, std::int64_t span) {
            if (span <= 0) return;
            const std::int64_t l = from + span - loop_ns_;
            if (l < left) left = l;
        };
        if (fd_ >= 0) {
            if (!server_->is_open()) take(handshake_from_ns_, handshake_ns_);
            if (server_->is_open()) take(last_packet_ns_, idle_ns_);
            if (has_output()) take(drained_ns_, output_ns_);
        }
        return left > 0 ? static_cast<double>(left) / 1e9 : 0.0;
    }

    // ------------------------------------------------------------ the client

    [[nodiscard]] bool attached() const noexcept { return fd_ >= 0; }
    [[nodiscard]] int fd() const noexcept { return fd_; }
    [[nodiscard]] std::string_view who() const noexcept { return {who_.data(), who_len_}; }
    /// Bytes queued for the client and not yet handed to the kernel.
    [[nodiscard]] std::size_t output() const noexcept { return staged_ + server_->pending(); }
    [[nodiscard]] bool has_output() const noexcept { return output() != 0; }

    /// A new client on `fd` (non-blocking): a fresh session starts. A
    /// socket is closed by the session when it ends; a tty stays the owner's.
    void attach(int fd, fd_kind kind, std::string_view who) noexcept {
        detach(nullptr);
        fd_ = fd;
        kind_ = kind;
        who_len_ = who.size() < who_.size() - 1 ? who.size() : who_.size() - 1;
        for (std::size_t i = 0; i != who_len_; ++i) who_[i] = who[i];
        who_[who_len_] = '\0';
        server_->disconnect();
        server_->take_events();
        noise_in_.reseed();
        noise_out_.reseed();
        hang_up_ = false;
        forced_drop_ = false;
        staged_ = staged_at_ = 0;
        bytes_in_ = 0;
        handshake_from_ns_ = loop_ns_;
        attached_ns_ = loop_ns_;
        cut_pending_ = false;
        last_packet_ns_ = loop_ns_;
        bytes_at_packet_ = 0;
        packets_seen_ = server_->stats().packets;
        mark_drained();
    }

    /// Ends the session (the socket closed), saying why (nothing if null).
    void detach(const char* why) noexcept {
        if (fd_ < 0) return;
        if (kind_ == fd_kind::socket) ::close(fd_);
        fd_ = -1;
        hang_up_ = false;
        staged_ = staged_at_ = 0;
        server_->disconnect();
        server_->take_events();
        if (why) sayf("%s (%s)", why, peer());
        who_len_ = 0;
        who_[0] = '\0';
    }

    /// The events to poll the descriptor for.
    [[nodiscard]] short poll_events() const noexcept {
        return static_cast<short>(POLLIN | (has_output() ? POLLOUT : 0));
    }

    /// What poll() said of the descriptor: reads what arrived (at most
    /// max_read bytes), or ends the session on a hang-up.
    void on_poll(short revents) noexcept {
        if (fd_ >= 0 && (revents & (POLLIN | POLLHUP | POLLERR))) read_client();
    }

    /// The end of a turn: logs the server's events, sends what is queued,
    /// applies the timeouts.
    void finish_turn() noexcept {
        handle_events();
        flush();
        if (cut_pending_) end_cut();
        check_timeouts();
    }

    /// Links cut by a fault (server_options::fault) so far, and the last cut.
    [[nodiscard]] std::uint64_t link_cuts() const noexcept { return cuts_; }
    [[nodiscard]] const cut_report& last_cut() const noexcept { return last_cut_; }

    /// Whether the session dropped its client itself (a timeout) since the
    /// last call; a pty's owner then replaces the pty.
    bool take_forced_drop() noexcept {
        const bool d = forced_drop_;
        forced_drop_ = false;
        return d;
    }

    /// Bytes read from the client of the current (or last) session.
    [[nodiscard]] std::uint64_t bytes_in() const noexcept { return bytes_in_; }
    [[nodiscard]] std::uint64_t noise_out_corrupted() const noexcept { return noise_out_.corrupted(); }
    [[nodiscard]] std::uint64_t noise_in_corrupted() const noexcept { return noise_in_.corrupted(); }

private:
    [[nodiscard]] static std::int64_t to_ns(seconds s) noexcept {
        if (!(s > 0)) return 0;
        if (s > 1e6) s = 1e6;
        return static_cast<std::int64_t>(s * 1e9 + 0.5);
    }
    [[nodiscard]] const char* peer() const noexcept { return who_.data(); }  // NUL-terminated

    void mark_drained() noexcept {
        drained_ns_ = loop_ns_;
        dropped_base_ = server_->stats().output_dropped;
    }

    void read_client() noexcept {
        std::array<std::uint8_t, 4096> buf{};
        std::size_t total = 0;
        while (fd_ >= 0 && total < opt_.max_read) {
            const std::size_t want = opt_.max_read - total < buf.size() ? opt_.max_read - total : buf.size();
            const ssize_t n = kind_ == fd_kind::socket ? ::recv(fd_, buf.data(), want, 0) : ::read(fd_, buf.data(), want);
            if (n > 0) {
                const auto k = static_cast<std::size_t>(n);
                total += k;
                bytes_in_ += k;
                noise_in_.apply(buf.data(), k);
                server_->receive({buf.data(), k});
                continue;
            }
            if (n == 0) {
                if (kind_ == fd_kind::tty) return;  // nothing now
                handle_events();
                detach("client disconnected");
                return;
            }
            if (errno == EAGAIN || errno == EWOULDBLOCK) return;
            if (errno == EINTR) continue;
            handle_events();
            if (kind_ == fd_kind::tty && errno == EIO) {
                detach("client closed the port");
            } else {
                lost(errno);
            }
            return;
        }
    }

    void lost(int err) noexcept {
        std::array<char, 128> why{};
        std::snprintf(why.data(), why.size(), "client connection lost: %s", std::strerror(err));
        detach(why.data());
    }

    void flush() noexcept {
        while (fd_ >= 0) {
            if (staged_ == 0) {
                staged_at_ = 0;
                staged_ = server_->read(stage_.data(), stage_.size());
                if (staged_ == 0) break;
                noise_out_.apply(stage_.data(), staged_);
            }
            const std::uint8_t* p = stage_.data() + staged_at_;
            const ssize_t n = kind_ == fd_kind::socket ? ::send(fd_, p, staged_, MSG_NOSIGNAL) : ::write(fd_, p, staged_);
            if (n > 0) {
                staged_at_ += static_cast<std::size_t>(n);
                staged_ -= static_cast<std::size_t>(n);
                continue;
            }
            if (n < 0 && errno == EINTR) continue;
            if (n == 0 || errno == EAGAIN || errno == EWOULDBLOCK) break;
            if (kind_ == fd_kind::tty && errno == EIO) {
                detach("client closed the port");
            } else {
                lost(errno);
            }
            return;
        }
        if (fd_ < 0) return;
        if (!has_output()) {
            const std::uint64_t dropped = server_->stats().output_dropped - dropped_base_;
            if (dropped != 0) {
                sayf("output queue full for %s: %llu packets dropped in %.1f s; the client reads again", peer(),
                     static_cast<unsigned long long>(dropped), static_cast<double>(loop_ns_ - drained_ns_) / 1e9);
            }
            mark_drained();
            if (hang_up_) detach("session closed: disconnecting the client");
        }
    }

    /// A fault cut the link: what was queued before the cut has been handed
    /// to the kernel (as much as it took); the connection closes.
    void end_cut() noexcept {
        cut_pending_ = false;
        ++cuts_;
        const cut_report& c = last_cut_;
        const double into = static_cast<double>(loop_ns_ - attached_ns_) / 1e9;
        const std::size_t unsent = fd_ >= 0 ? output() : 0;
        std::array<char, 96> left{};
        if (unsent != 0) std::snprintf(left.data(), left.size(), "; %zu bytes queued before it not sent", unsent);
        if (c.what == cut_report::kind::mid_sip) {
            sayf("fault: cut the link mid-SIP %u: its first %zu of %zu bytes sent, then the connection closed, "
                 "%.3f s into the session, after %u whole SIPs%s (%s)",
                 static_cast<unsigned>(c.sip), c.bytes_queued, c.sip_bytes, into, static_cast<unsigned>(c.sips_before),
                 left.data(), peer());
        } else {
            std::array<char, 16> value{};
            if (c.has_value) std::snprintf(value.data(), value.size(), " %d", static_cast<int>(c.value));
            sayf("fault: cut the link right after %.*s%s (its receipt %u in the session): the connection closed "
                 "before anything else was sent, %.3f s into the session, after %u SIPs%s (%s)",
                 static_cast<int>(c.command.size()), c.command.data(), value.data(), static_cast<unsigned>(c.receipts),
                 into, static_cast<unsigned>(c.sips_before), left.data(), peer());
        }
        forced_drop_ = fd_ >= 0;  // a pty's owner replaces it: its client sees the hang-up
        detach(nullptr);
    }

    void check_timeouts() noexcept {
        if (fd_ < 0) return;
        const server_stats& st = server_->stats();
        if (st.packets != packets_seen_) {
            packets_seen_ = st.packets;
            last_packet_ns_ = loop_ns_;
            bytes_at_packet_ = bytes_in_;
        }
        std::array<char, 320> why{};
        if (!server_->is_open() && handshake_ns_ > 0 && loop_ns_ - handshake_from_ns_ >= handshake_ns_) {
            std::snprintf(why.data(), why.size(),
                          "no session opened by %s within %.1f s (%llu bytes received, handshake at %.*s); client dropped",
                          peer(), static_cast<double>(handshake_ns_) / 1e9, static_cast<unsigned long long>(bytes_in_),
                          static_cast<int>(to_string(server_->state()).size()), to_string(server_->state()).data());
        } else if (server_->is_open() && idle_ns_ > 0 && loop_ns_ - last_packet_ns_ >= idle_ns_) {
            std::snprintf(why.data(), why.size(),
                          "no complete packet from %s for %.1f s (%llu bytes received meanwhile); client dropped", peer(),
                          static_cast<double>(idle_ns_) / 1e9,
                          static_cast<unsigned long long>(bytes_in_ - bytes_at_packet_));
        } else if (has_output() && output_ns_ > 0 && loop_ns_ - drained_ns_ >= output_ns_) {
            std::snprintf(why.data(), why.size(),
                          "output queue full for %s: %llu packets dropped, %zu bytes unsent in %.1f s; client dropped",
                          peer(), static_cast<unsigned long long>(st.output_dropped - dropped_base_), output(),
                          static_cast<double>(loop_ns_ - drained_ns_) / 1e9);
        } else {
            return;
        }
        say(std::string_view{why.data()});
        forced_drop_ = true;
        detach(nullptr);
    }

    void handle_events() noexcept {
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
        // ev::output_overflow: counted, and logged once per episode by flush() or the output timeout.
        if (e & ev::link_cut) {
            cut_pending_ = true;  // finish_turn() sends what came before it, then closes
            last_cut_ = server_->cut();
        }
        if (e & ev::closed) {
            say("client sent CLOSE: session closed");
            if (kind_ == fd_kind::socket) {
                hang_up_ = true;  // as AMRISim does
            } else {
                handshake_from_ns_ = loop_ns_;  // the port stays open: a new handshake may follow
            }
        }
    }

    arcos_server* server_;
    session_options opt_;
    log_fn log_;
    byte_noise noise_out_;
    byte_noise noise_in_;
    std::int64_t handshake_ns_ = 0;
    std::int64_t idle_ns_ = 0;
    std::int64_t output_ns_ = 0;
    std::int64_t max_pause_ns_ = 1'000'000'000;

    bool started_ = false;
    clock::time_point last_{};
    std::int64_t loop_ns_ = 0;
    std::uint64_t freezes_ = 0;
    std::uint64_t sessions_seen_ = 0;
    std::uint64_t sip_base_ = 0;

    int fd_ = -1;
    fd_kind kind_ = fd_kind::socket;
    std::array<char, 160> who_{};
    std::size_t who_len_ = 0;
    bool hang_up_ = false;
    bool forced_drop_ = false;
    std::uint64_t bytes_in_ = 0;
    std::uint64_t bytes_at_packet_ = 0;
    std::uint64_t packets_seen_ = 0;
    std::int64_t handshake_from_ns_ = 0;
    std::int64_t attached_ns_ = 0;
    bool cut_pending_ = false;
    std::uint64_t cuts_ = 0;
    cut_report last_cut_{};
    std::int64_t last_packet_ns_ = 0;
    std::int64_t drained_ns_ = 0;
    std::uint64_t dropped_base_ = 0;
    std::array<std::uint8_t, stage_size> stage_{};
    std::size_t staged_ = 0;
    std::size_t staged_at_ = 0;
};

}  // namespace borg::sim
