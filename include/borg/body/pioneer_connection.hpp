// borg/body/pioneer_connection.hpp - one ARCOS session with a Pioneer: the
// handshake, the SIP stream decoded into a robot state, the loss of SIPs,
// and the goodbye.
//
//   auto tcp = borg::body::tcp_client::connect("127.0.0.1", 8101);
//   if (!tcp) die(tcp.error());
//   borg::body::pioneer_connection robot{std::move(*tcp), {.enable_motors = true}};
//   if (!robot.connect()) die(robot.error());   // "cannot connect to 127.0.0.1:8101: no answer to SYNC0 after 5 tries"
//   for (;;) { robot.update(); use(robot.state().pose.x, robot.now()); }   // never blocks
//   robot.disconnect();                                                   // ENABLE 0, CLOSE
//
// The connection owns its clock (connection_clock.hpp): the steady clock by
// default, or one given to the constructor (manual_clock{&t} on simulated
// time). connect(), update() and every timer read it; nothing takes a time
// from outside, so a session cannot be driven on two time bases, and now()
// gives the same time to the executive.
//
// The handshake, as ARIA's client does it:
// - SYNC0, SYNC1, SYNC2 in turn, each waiting up to `sync_timeout` (1 s)
//   for its echo. An unanswered step is a try; the handshake starts again
//   from SYNC0, and after `max_tries` (5) tries it fails with
//   "no answer to SYNC<n> after <k> tries"; if bytes arrived meanwhile, it
//   says how many and what the decoder made of them ("(168703 bytes
//   arrived, none a valid packet: ...; wrong baud rate or not an ARCOS
//   robot?)"), so noise is told apart from silence. A reply with the wrong number
//   starts it again from SYNC0 (a late duplicate of the previous step's
//   echo is ignored rather than taken for a wrong reply). A SIP means the
//   robot was left open by an earlier client: CLOSE is sent, the bytes that
//   still arrive are dropped for `close_drain` s, and the handshake starts
//   over. After `max_restarts` restarts it fails.
// - The SYNC2 reply names the robot, its class and its subclass; the
//   subclass (lower-cased) picks the robot parameters (arcos::find_params;
//   `fallback_params` for an unknown one, else the connection is refused).
//   A reply that cannot be read fails at once, saying what is missing
//   ("the reply to SYNC2 could not be read (it has no data: ...)"). The
//   three names are the robot's text: robot_name(), robot_class(),
//   robot_subclass() and every message hold them escaped by
//   arcos::escape_text() (control bytes and invalid UTF-8 as \xNN), so a
//   terminal escape sequence in a name is shown, never acted on.
// - `open_delay` (0.1 s, one robot cycle) after the SYNC2 reply, OPEN 1 as
//   ARIA sends it (with its argument: a bare OPEN is byte for byte SYNC1,
//   which a robot still in its handshake would take for one); then, with
//   `request_config`, CONFIG every 0.2 s until the 0x20
//   packet comes or 1 s passed; then connected, and with `enable_motors`
//   ENABLE 1. A CONFIG packet that parse_config() cannot read never
//   replaces a good one: it is counted (stats().bad_configs) and said once
//   a session in message(); config() keeps the last good one.
// - The whole handshake is bounded by `connect_timeout`.
// connect() calls an idle callable between polls (waiting on the transport
// by default; a test on simulated time steps its simulator there).
//
// Once connected, every SIP is decoded (arcos::decode_sip) into state(),
// with the odometry unwrapped (arcos::odometry). No SIP for `sip_timeout`
// (2 s) makes the status sip_lost, with a message (which counts the SIPs
// that came but were too short to read), and the motors are told
// to stop (STOP, VEL 0, RVEL 0) if the link still takes writes; SIPs that
// come back make it connected again. A transport that closes makes it
// closed. disconnect() sends ENABLE 0 and CLOSE and closes the transport.
//
// Reconnecting (opt-in, `reconnect.enabled`): a link that closed, a
// handshake that failed, or SIPs lost for `reconnect.lost_timeout` (a robot
// that rebooted) make the status `reconnecting`: after `first_delay` s the
// transport is opened again (a reopenable_transport: tcp_client and
// serial_port dial / open the same address again; any other is reused if
// it is still open) and the handshake starts over, the wait doubling up to
// `max_delay` after each failed attempt. state().connected (robot.connected
// in memory) is false throughout; once connected, the wait starts again
// from `first_delay`.
//
// Nothing allocates after construction; nothing throws.
#pragma once

#include <array>
#include <chrono>
#include <cstdarg>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <string_view>
#include <thread>
#include <utility>

#include "borg/attributes.hpp"
#include "borg/body/arcos/commands.hpp"
#include "borg/body/arcos/config_packet.hpp"
#include "borg/body/arcos/decoder.hpp"
#include "borg/body/arcos/identity.hpp"
#include "borg/body/arcos/odometry.hpp"
#include "borg/body/arcos/packet.hpp"
#include "borg/body/arcos/robot_params.hpp"
#include "borg/body/arcos/sip.hpp"
#include "borg/body/connection_clock.hpp"
#include "borg/body/transport.hpp"
#include "borg/time.hpp"

namespace borg::body {

/// The reconnect policy (off unless `enabled`).
struct reconnect_options {
    bool enabled = false;
    seconds first_delay = 0.1;   // after a loss, the first attempt this much later
    seconds max_delay = 0.5;     // the wait doubles after each failed attempt, up to this
    seconds lost_timeout = 5.0;  // SIPs lost this long: the session is dropped and opened again
};

struct connection_options {
    seconds sync_timeout = 1.0;      // each SYNC step waits this long for its echo
    int max_tries = 5;               // unanswered SYNC steps before giving up
    int max_restarts = 10;           // wrong replies and left-open robots before giving up
    seconds connect_timeout = 15.0;  // the whole handshake
    seconds close_drain = 0.3;       // after CLOSE to a robot left open: bytes dropped this long
    bool request_config = true;      // ask for the CONFIG packet after OPEN
    seconds config_interval = 0.2;   // CONFIG re-sent this often ...
    seconds config_timeout = 1.0;    // ... until this long after OPEN
    seconds open_delay = 0.1;        // after the SYNC2 reply, OPEN this much later (one robot cycle, as ARIA waits)
    bool enable_motors = false;      // ENABLE 1 once connected
    seconds sip_timeout = 2.0;       // no SIP this long: sip_lost, motors stopped
    /// The parameters for a subclass find_params does not know (nullptr: refuse the robot).
    const arcos::robot_params* fallback_params = nullptr;
    reconnect_options reconnect{};
};

enum class link_status : std::uint8_t {
    idle,        // not started
    connecting,  // handshake under way
    connected,   // SIPs flowing
    sip_lost,    // connected, but no SIP for sip_timeout; the motors were told to stop
    failed,        // the handshake failed: error() says why
    closed,        // disconnected, or the transport closed
    reconnecting,  // lost, and opening the link again (reconnect.enabled)
};

[[nodiscard]] constexpr std::string_view to_string(link_status s) noexcept {
    switch (s) {
        case link_status::idle: return "idle";
        case link_status::connecting: return "connecting";
        case link_status::connected: return "connected";
        case link_status::sip_lost: return "sip_lost";
        case link_status::failed: return "failed";
        case link_status::closed: return "closed";
        case link_status::reconnecting: return "reconnecting";
    }
    return "?";
}

/// Where the handshake is.
enum class handshake_phase : std::uint8_t { none, sync0, sync1, sync2, opening, closing, config, done };

/// What the robot's SIPs said, in SI units.
struct pioneer_state {
    bool connected = false;            // status connected (not lost, not closed)
    arcos::robot_state sip{};          // the last SIP, decoded (x/y there wrap; use pose)
    arcos::pose pose{};                // m, m, rad: the odometry, unwrapped
    double total_rotation = 0;         // rad, whole turns counted
    std::uint64_t sips = 0;            // SIPs decoded since the session opened
    seconds last_sip_at = never;       // the caller's time of the last SIP
    const arcos::robot_params* params = nullptr;
};

/// Packets sent, by command number: a count for each number ARCOS assigns
/// (0-127, and the simulators' 224-239); the numbers between (128-223,
/// 240-255), which no robot reads, share one count.
class command_counts {
public:
    constexpr void count(std::uint8_t c) noexcept { ++n_[slot(c)]; }
    [[nodiscard]] constexpr std::uint32_t operator[](std::uint8_t c) const noexcept { return n_[slot(c)]; }

private:
    static constexpr std::size_t unassigned = 128 + 16;
    static constexpr std::size_t slot(std::uint8_t c) noexcept {
        return c < 128 ? c : (c >= 224 && c < 240 ? c - 224 + 128 : unassigned);
    }
    std::array<std::uint32_t, unassigned + 1> n_{};
};

/// The session's counts. The bytes and the packets sent are 64-bit; the
/// rest count events that come at most a few times a second (4 x 10^9 of
/// them is years of a robot's link), in 32 bits.
struct connection_stats {
    std::uint64_t packets_sent = 0;
    std::uint64_t bytes_sent = 0;
    std::uint64_t bytes_received = 0;    // every byte read from the transport
    std::uint32_t packets_dropped = 0;   // did not fit the output buffer
    std::uint32_t sync_tries = 0;        // unanswered SYNC steps
    std::uint32_t restarts = 0;          // wrong replies and left-open robots
    std::uint32_t left_open_closes = 0;  // CLOSEs sent to a robot left open
    std::uint32_t config_packets = 0;
    std::uint32_t bad_configs = 0;       // CONFIG packets parse_config could not read (not kept)
    std::uint32_t bad_sips = 0;          // SIPs too short to decode
    std::uint32_t sip_losses = 0;        // times the SIPs stopped for sip_timeout
    std::uint32_t motor_stops = 0;       // times STOP, VEL 0, RVEL 0 were sent for a loss
    std::uint32_t reconnect_attempts = 0;  // transports reopened / handshakes started again
    std::uint32_t reconnects = 0;          // sessions connected again after a loss
    /// Packets sent, by command number.
    command_counts sent{};
    [[nodiscard]] std::uint32_t sent_of(arcos::command c) const noexcept { return sent[static_cast<std::uint8_t>(c)]; }
};

namespace detail {
template <class...>
inline constexpr bool no_time_argument = false;
}  // namespace detail

template <transport Transport, connection_clock Clock = steady_clock_seconds>
class pioneer_connection {
public:
    /// Bytes kept for sending when the transport does not take them at once (transport.hpp).
    static constexpr std::size_t output_capacity = output_buffer_size_v<Transport>;
    using transport_type = Transport;
    using clock_type = Clock;

    /// A connection on a default-constructed Clock (the steady clock by default).
    explicit pioneer_connection(Transport t, const connection_options& o = {}) noexcept
        requires std::default_initializable<Clock>
        : pioneer_connection(std::move(t), Clock{}, o) {}
    /// A connection on `clock`: every time of the session is read from it.
    pioneer_connection(Transport t, Clock clock, const connection_options& o = {}) noexcept
        : transport_(std::move(t)), clock_(std::move(clock)), opt_(o) {
        describe_.assign(transport_.describe());
    }
    pioneer_connection(const pioneer_connection&) = delete;
    pioneer_connection& operator=(const pioneer_connection&) = delete;

    /// The connection's time: what its timers and state().last_sip_at are
    /// on; tick the executive with it.
    [[nodiscard]] seconds now() const noexcept { return clock_(); }
    /// The time the last update() (or connect step) read from the clock:
    /// what its SIPs and timers were stamped with, without another reading.
    [[nodiscard]] seconds updated_at() const noexcept { return now_; }
    [[nodiscard]] const Clock& clock() const noexcept { return clock_; }

    // ------------------------------------------------------------ connecting

    /// Starts the handshake now (non-blocking; update() carries it on).
    void start() noexcept { start_at(clock_()); }

    template <class... A>
    void start(A&&...) noexcept {
        static_assert(detail::no_time_argument<A...>,
                      "borg body: pioneer_connection::start() takes no time: the connection reads its own clock "
                      "(the one given to its constructor; see connection_clock.hpp)");
    }

private:
    void start_at(seconds now) noexcept {
        now_ = now;
        closed_by_us_ = false;
        status_ = link_status::connecting;
        error_.clear();
        message_.assign("connecting to ");
        message_.append(describe_);
        tries_ = 0;
        restarts_ = 0;
        connect_deadline_ = now + opt_.connect_timeout;
        decoder_.reset();
        handshake_decoder_ = decoder_.stats();
        handshake_bytes_ = stats_.bytes_received;
        stale_echoes_ = 0;
        session_bad_configs_ = 0;
        bad_sips_at_last_sip_ = stats_.bad_sips;
        std::construct_at(&state_);  // afresh in place: no 752-byte temporary on the stack (state_ = {} made one)
        odometry_.reset();
        config_.reset();
        sip_cycle_ = 0;
        params_ = nullptr;
        if (!transport_.is_open()) {
            fail("the link is closed (%s)", str(transport_.last_error()));
            return;
        }
        send_sync(0, now);
    }

public:
    /// The whole handshake, blocking but bounded (connect_timeout): calls
    /// `idle()` between polls. True once connected.
    template <class Idle>
        requires std::invocable<Idle&>
    bool connect(Idle&& idle) {
        start();
        std::uint64_t spins = 0;
        while (status_ == link_status::connecting) {
            idle();
            update();
            if (++spins > 100'000'000) {
                fail("the clock did not advance");
                break;
            }
        }
        return status_ == link_status::connected;
    }
    /// connect(), waiting on the transport between polls.
    bool connect() {
        return connect([this] { wait_a_little(); });
    }

    template <class A, class B, class... More>
    bool connect(A&&, B&&, More&&...) {
        static_assert(detail::no_time_argument<A, B, More...>,
                      "borg body: pioneer_connection::connect() takes no clock: the connection reads its own (give "
                      "it to the constructor: pioneer_connection{transport, clock, options}); connect(idle) takes "
                      "only the callable run between polls");
        return false;
    }

    // ------------------------------------------------------------ running

    /// Sends what is queued, reads and decodes what arrived, runs the
    /// handshake's, the SIP watch's and the reconnect policy's timers, all
    /// at now(). Never blocks. Returns the number of SIPs decoded.
    std::size_t update() noexcept { return update_at(clock_()); }

    template <class... A>
        requires(sizeof...(A) > 0)
    std::size_t update(A&&...) noexcept {
        static_assert(detail::no_time_argument<A...>,
                      "borg body: pioneer_connection::update() takes no time: the connection reads its own clock "
                      "(the one given to its constructor; see connection_clock.hpp), so it cannot be driven on "
                      "two time bases; use now() for the executive's tick");
        return 0;
    }

private:
    std::size_t update_at(seconds now) noexcept {
        new_sips_ = 0;
        now_ = now;
        flush();
        std::array<std::uint8_t, read_chunk_size_v<Transport>> buf;  // written by read() before it is read
        const auto on = [this](arcos::packet_view p) { on_packet(p); };  // one type: the decoder's drain once
        for (int i = 0; i != 64 && transport_.is_open(); ++i) {
            const std::size_t n = transport_.read(buf.data(), buf.size());
            if (n == 0) break;
            stats_.bytes_received += n;
            decoder_.feed(arcos::byte_span{buf.data(), n}, now, on);
        }
        decoder_.poll(now, on);
        if (!transport_.is_open()) on_transport_closed();
        timers(now);
        if (opt_.reconnect.enabled) reconnect_timers(now);
        flush();
        state_.connected = status_ == link_status::connected;
        return new_sips_;
    }

public:

    /// Queues a packet for the robot and sends what the link takes now.
    /// False if the link is closed or the output buffer is full.
    bool send(const arcos::packet& p) noexcept {
        if (!transport_.is_open() || p.empty()) return false;
        const auto w = p.wire();
        if (w.size() > output_capacity - out_size_) {
            ++stats_.packets_dropped;
            return false;
        }
        std::size_t tail = (out_head_ + out_size_) % output_capacity;
        for (const std::uint8_t b : w) {
            out_[tail] = b;
            tail = (tail + 1) % output_capacity;
        }
        out_size_ += w.size();
        ++stats_.packets_sent;
        stats_.bytes_sent += w.size();
        stats_.sent.count(p.type());
        flush();
        return true;
    }

    /// Tells the motors to stop: STOP, VEL 0, RVEL 0 (what a lost link gets).
    BORG_COLD void stop_motors() noexcept {
        send_command(arcos::command::stop);
        send_command(arcos::command::vel, 0);
        send_command(arcos::command::rvel, 0);
    }

    /// Ends the session: ENABLE 0 and CLOSE (as ARIA sends them), then
    /// closes the transport.
    void disconnect() noexcept {
        if (transport_.is_open()) {
            if (status_ == link_status::connected || status_ == link_status::sip_lost ||
                (status_ == link_status::connecting && phase_ == handshake_phase::config)) {
                send_command(arcos::command::enable, 0);
                send_command(arcos::command::close, 1);
            }
            flush();
            transport_.close();
        }
        if (status_ != link_status::failed) {
            message_.assign("disconnected from ");
            message_.append(describe_);
            status_ = link_status::closed;
        }
        closed_by_us_ = true;
        phase_ = handshake_phase::none;
        state_.connected = false;
    }

    // ------------------------------------------------------------ state

    [[nodiscard]] link_status status() const noexcept { return status_; }
    [[nodiscard]] bool connected() const noexcept { return status_ == link_status::connected; }
    /// Sending makes sense (connected, or lost but the link is up).
    [[nodiscard]] bool session_open() const noexcept {
        return (status_ == link_status::connected || status_ == link_status::sip_lost) && transport_.is_open();
    }
    [[nodiscard]] handshake_phase phase() const noexcept { return phase_; }
    /// Why connecting failed: "cannot connect to <describe()>: ..." ("" if it did not).
    [[nodiscard]] std::string_view error() const noexcept { return error_; }
    /// The latest thing worth telling a person (connected, SIPs lost, resumed, link closed, ...).
    [[nodiscard]] std::string_view message() const noexcept { return message_; }
    [[nodiscard]] const pioneer_state& state() const noexcept { return state_; }
    /// Whether the link is down for good: closed (not by disconnect()) or
    /// failed, with no reconnect policy to bring it back.
    [[nodiscard]] bool lost() const noexcept {
        return !closed_by_us_ && (status_ == link_status::closed || status_ == link_status::failed);
    }
    /// The robot's parameters, picked by its subclass (nullptr before SYNC2).
    [[nodiscard]] const arcos::robot_params* params() const noexcept { return params_; }
    [[nodiscard]] std::string_view robot_name() const noexcept { return name_; }
    [[nodiscard]] std::string_view robot_class() const noexcept { return class_; }
    [[nodiscard]] std::string_view robot_subclass() const noexcept { return subclass_; }
    /// The last CONFIG packet that could be read, if one came. Its strings
    /// are the robot's bytes as sent: escape them (arcos::escape_text)
    /// before printing.
    [[nodiscard]] std::optional<arcos::robot_config> config() const noexcept {
        if (!config_) return std::nullopt;
        return arcos::parse_config(config_->view());
    }
    /// The SIP cycle (ms) of the last CONFIG packet that could be read, kept
    /// when it was read (config()->sip_cycle without parsing it again); 0
    /// before one came in this session.
    [[nodiscard]] unsigned sip_cycle_ms() const noexcept { return sip_cycle_; }
    [[nodiscard]] const connection_stats& stats() const noexcept { return stats_; }
    [[nodiscard]] const arcos::decoder_stats& decoder_stats() const noexcept { return decoder_.stats(); }
    [[nodiscard]] Transport& transport() noexcept { return transport_; }
    [[nodiscard]] const Transport& transport() const noexcept { return transport_; }
    [[nodiscard]] std::string_view describe() const noexcept { return describe_; }
    [[nodiscard]] const connection_options& options() const noexcept { return opt_; }
    /// Bytes waiting to be sent.
    [[nodiscard]] std::size_t pending_output() const noexcept { return out_size_; }
    /// The earliest time at which update() has work to do if no byte
    /// arrives: output the transport did not take, a handshake step's or
    /// the whole handshake's deadline, the next CONFIG request, the SIP
    /// watch (the last SIP + sip_timeout), the reconnect policy's next step,
    /// a packet cut short to give up (arcos::decoder's timeout). +infinity
    /// when only a byte can change anything. A loop that sleeps between
    /// interrupts (firmware) calls update() when a byte came or now() >=
    /// next_due(), and skips it otherwise: the same results as an update at
    /// every wake-up, without its cost (tested side by side). A time in the
    /// past means now.
    [[nodiscard]] seconds next_due() const noexcept {
        constexpr seconds none = std::numeric_limits<seconds>::infinity();
        if (out_size_ != 0) return now_;
        seconds due = decoder_.buffered() != 0 ? decoder_.last_byte() + decoder_.timeout() : none;
        const auto sooner = [&due](seconds t) { due = t < due ? t : due; };
        switch (status_) {
            case link_status::connecting:
                sooner(connect_deadline_);
                switch (phase_) {
                    case handshake_phase::config:
                        sooner(next_config_at_);
                        sooner(phase_deadline_);
                        break;
                    case handshake_phase::sync0:
                    case handshake_phase::sync1:
                    case handshake_phase::sync2:
                    case handshake_phase::opening:
                    case handshake_phase::closing: sooner(phase_deadline_); break;
                    default: break;
                }
                break;
            case link_status::connected:
                sooner(sip_watch_since() + opt_.sip_timeout);
                break;
            case link_status::sip_lost:
                if (opt_.reconnect.enabled) sooner(lost_since_ + opt_.reconnect.lost_timeout);
                break;
            case link_status::closed:
            case link_status::failed:
                if (opt_.reconnect.enabled && !closed_by_us_) sooner(now_);
                break;
            case link_status::reconnecting: sooner(dialing_ ? now_ : next_attempt_at_); break;
            case link_status::idle: break;
        }
        return due;
    }
    /// SIPs decoded in the last update().
    [[nodiscard]] std::size_t new_sips() const noexcept { return new_sips_; }

private:
    static const char* str(std::string_view s) noexcept { return s.empty() ? "" : s.data(); }

    void wait_a_little() noexcept {
        if constexpr (waitable_transport<Transport>) {
            transport_.wait_readable(0.01);
        } else {
            std::this_thread::sleep_for(std::chrono::milliseconds(1));
        }
    }

    void flush() noexcept {
        while (out_size_ != 0 && transport_.is_open()) {
            const std::size_t first = out_size_ < output_capacity - out_head_ ? out_size_ : output_capacity - out_head_;
            const std::size_t n = transport_.write(out_.data() + out_head_, first);
            out_head_ = (out_head_ + n) % output_capacity;
            out_size_ -= n;
            if (n < first) break;
        }
        if (!transport_.is_open()) out_head_ = out_size_ = 0;
    }

    /// The handshake failed: error() and message() are "cannot connect to
    /// <describe()>: " and the printf-style why, formatted in place.
    BORG_COLD __attribute__((format(printf, 2, 3))) void fail(const char* fmt, ...) noexcept {
        error_.assign("cannot connect to ");
        error_.append(describe_);
        error_.append(": ");
        va_list args;
        va_start(args, fmt);
        error_.append_vformat(fmt, args);
        va_end(args);
        failed();
    }
    /// The handshake failed with error_ as it is.
    void failed() noexcept {
        message_ = error_;
        status_ = link_status::failed;
        phase_ = handshake_phase::none;
    }

    /// A command without (or with an integer) argument: its packet is built
    /// here, out of line, so that no caller's frame holds one.
    BORG_COLD void send_command(arcos::command c) noexcept { send(arcos::command_packet(c)); }
    BORG_COLD void send_command(arcos::command c, std::int64_t arg) noexcept { send(arcos::command_packet(c, arg)); }

    void send_sync(int k, seconds now) noexcept {
        phase_ = k == 0 ? handshake_phase::sync0 : (k == 1 ? handshake_phase::sync1 : handshake_phase::sync2);
        send_command(static_cast<arcos::command>(k));  // SYNC0, SYNC1, SYNC2 are commands 0, 1, 2
        phase_deadline_ = now + opt_.sync_timeout;
    }

    [[nodiscard]] int sync_step() const noexcept {
        return phase_ == handshake_phase::sync0 ? 0 : (phase_ == handshake_phase::sync1 ? 1 : 2);
    }

    /// Robot-supplied text into t, escaped (arcos::escape_text), in place.
    template <std::size_t C>
    static void escape_into(text<C>& t, std::string_view s, bool lower_case = false) noexcept {
        t.clear();
        t.append_with([&](char* out, std::size_t room) { return arcos::escape_text(s, out, room, lower_case); });
    }

    /// What arrived in this handshake, for "no answer", after `out`:
    /// nothing if nothing did, else the bytes and what the decoder made of them.
    void append_handshake_noise(error_text& out) const noexcept {
        using ull = unsigned long long;
        const arcos::decoder_stats& d = decoder_.stats();
        const arcos::decoder_stats& b = handshake_decoder_;
        const ull bytes = stats_.bytes_received - handshake_bytes_;
        if (bytes == 0) return;
        const ull packets = d.packets - b.packets;
        if (packets != 0) {
            if (stale_echoes_ != 0) {
                out.append_format(" (%llu bytes arrived in %llu packets; %u repeated an earlier echo instead of answering)",
                                  bytes, packets, stale_echoes_);
            } else {
                out.append_format(" (%llu bytes arrived in %llu packet%s, none an answer to SYNC%d)", bytes, packets,
                                  packets == 1 ? "" : "s", sync_step());
            }
            return;
        }
        out.append_format(" (%llu bytes arrived, none a valid packet", bytes);
        const char* sep = ": ";
        const auto part = [&out, &sep](ull n, const char* one, const char* many) {
            if (n == 0) return;
            out.append_format("%s%llu %s", sep, n, n == 1 ? one : many);
            sep = ", ";
        };
        part(d.unknown_type - b.unknown_type, "packet of an unknown type", "packets of unknown types");
        part(d.bad_checksum - b.bad_checksum, "bad checksum", "bad checksums");
        part(d.bad_length - b.bad_length, "bad length", "bad lengths");
        part(d.truncated - b.truncated, "packet cut short", "packets cut short");
        part(d.skipped_bytes - b.skipped_bytes, "junk byte", "junk bytes");
        out.append("; wrong baud rate or not an ARCOS robot?)");
    }

    /// A restart (wrong reply or left-open robot); false if there were too many.
    BORG_COLD bool count_restart(std::uint8_t got) noexcept {
        ++stats_.restarts;
        if (++restarts_ > opt_.max_restarts) {
            fail("the handshake kept starting over (%d times; last reply: packet type 0x%02X while waiting for the "
                 "echo of SYNC%d%s)",
                 restarts_ - 1, static_cast<unsigned>(got), sync_step(),
                 arcos::is_sip_type(got) ? ", a SIP: the robot goes on sending SIPs after CLOSE" : "");
            return false;
        }
        return true;
    }

    void on_packet(arcos::packet_view p) noexcept {
        switch (phase_) {
            case handshake_phase::sync0:
            case handshake_phase::sync1:
            case handshake_phase::sync2: on_handshake_packet(p); return;
            case handshake_phase::opening:
            case handshake_phase::closing: return;  // before OPEN: what the robot still sends
            case handshake_phase::config:
            case handshake_phase::done: on_session_packet(p); return;
            case handshake_phase::none: return;
        }
    }

    BORG_COLD void on_handshake_packet(arcos::packet_view p) noexcept {
        const int k = sync_step();
        const std::uint8_t type = p.type();
        if (type == k) {
            if (k < 2) {
                send_sync(k + 1, now_);
            } else {
                on_sync2_reply(p);
            }
            return;
        }
        if (arcos::is_sip_type(type)) {
            // The robot is still open from an earlier client.
            if (!count_restart(type)) return;
            ++stats_.left_open_closes;
            send_command(arcos::command::close, 1);
            phase_ = handshake_phase::closing;
            phase_deadline_ = now_ + opt_.close_drain;
            message_.format("%s was left open by an earlier client: CLOSE sent, starting over", describe_.c_str());
            return;
        }
        if (k > 0 && type == k - 1 && p.data().empty()) {  // a late duplicate echo of the previous step
            ++stale_echoes_;
            return;
        }
        if (!count_restart(type)) return;
        send_sync(0, now_);
    }

    BORG_COLD void on_sync2_reply(arcos::packet_view p) noexcept {
        arcos::robot_identity who;
        const arcos::sync2_fault fault = arcos::read_sync2_reply(p, who);
        escape_into(name_, who.name);
        escape_into(class_, who.robot_class);
        switch (fault) {
            case arcos::sync2_fault::none: break;
            case arcos::sync2_fault::no_data:
                return fail("the reply to SYNC2 could not be read (it has no data: the robot's name, class and "
                            "subclass are missing)");
            case arcos::sync2_fault::no_class:
                return fail("the reply to SYNC2 could not be read (it ends after the robot's name '%s': its class "
                            "and subclass are missing)",
                            name_.c_str());
            case arcos::sync2_fault::no_subclass:
                return fail("the reply to SYNC2 could not be read (it ends after the robot's name '%s' and class "
                            "'%s': its subclass is missing)",
                            name_.c_str(), class_.c_str());
            default:
                return fail("the reply to SYNC2 could not be read (packet type 0x%02X)", static_cast<unsigned>(p.type()));
        }
        // Lower-cased (as ARIA does) as it is escaped; an escape's hex digits stay as written.
        escape_into(subclass_, who.subclass, true);
        params_ = arcos::find_params(subclass_.view());
        if (!params_) params_ = opt_.fallback_params;
        if (!params_) {
            fail("no parameters for robot subclass '%s' (robot '%s', class '%s')", subclass_.c_str(), name_.c_str(),
                 class_.c_str());
            return;
        }
        state_.params = params_;
        phase_ = handshake_phase::opening;
        phase_deadline_ = now_ + opt_.open_delay;
        if (opt_.open_delay <= 0) open_session();
    }

    /// OPEN 1 (with its argument, as ARIA sends it: a bare OPEN is the same
    /// bytes as SYNC1), then CONFIG.
    BORG_COLD void open_session() noexcept {
        send_command(arcos::command::open, 1);
        if (opt_.request_config) {
            phase_ = handshake_phase::config;
            send_command(arcos::command::config, 1);
            next_config_at_ = now_ + opt_.config_interval;
            phase_deadline_ = now_ + opt_.config_timeout;
        } else {
            finish_connect();
        }
    }

    BORG_COLD void finish_connect() noexcept {
        phase_ = handshake_phase::done;
        status_ = link_status::connected;
        connected_at_ = now_;
        if (reconnect_episode_) {
            ++stats_.reconnects;
            message_.format("connected to %s again after %u attempt%s: %s (%s %s)", describe_.c_str(),
                            reconnect_tries_, reconnect_tries_ == 1 ? "" : "s", name_.c_str(), class_.c_str(),
                            subclass_.c_str());
            reconnect_episode_ = false;
            reconnect_tries_ = 0;
        } else {
            message_.format("connected to %s: %s (%s %s)", describe_.c_str(), name_.c_str(), class_.c_str(),
                            subclass_.c_str());
        }
        if (!config_ && session_bad_configs_ != 0) {
            message_.append_format("; no readable CONFIG (%u could not be read)", session_bad_configs_);
        }
        if (opt_.enable_motors) send_command(arcos::command::enable, 1);
    }

    void on_session_packet(arcos::packet_view p) noexcept {
        const std::uint8_t type = p.type();
        if (arcos::is_sip_type(type)) {
            on_sip(p);
            return;
        }
        if (type == arcos::config_packet_type) on_config(p);
    }

    BORG_COLD void on_config(arcos::packet_view p) noexcept {
        ++stats_.config_packets;
        if (!read_config(p)) {
            ++stats_.bad_configs;
            if (session_bad_configs_++ == 0 && phase_ == handshake_phase::done) {
                message_.format("a CONFIG packet from %s could not be read (%u data bytes: it ends before its "
                                "required fields do); %s",
                                describe_.c_str(), static_cast<unsigned>(p.data().size()),
                                config_ ? "the last good one is kept" : "no CONFIG is kept");
            }
            return;  // the last good one stays; in the handshake, CONFIG is asked for again
        }
        config_.emplace(p);
        if (phase_ == handshake_phase::config) finish_connect();
    }

    /// Whether parse_config() reads p; if it does, its SIP cycle is kept.
    /// Out of line: the fields read are on the stack only here.
    BORG_COLD bool read_config(arcos::packet_view p) noexcept {
        const auto cycle = arcos::config_sip_cycle(p);
        if (!cycle) return false;
        sip_cycle_ = *cycle;
        return true;
    }

    void on_sip(arcos::packet_view p) noexcept {
        if (!params_) return;
        if (arcos::decode_sip(p, *params_, state_.sip) != arcos::sip_status::ok) {
            ++stats_.bad_sips;
            return;
        }
        state_.pose = odometry_.update(state_.sip, *params_);
        state_.total_rotation = odometry_.total_rotation();
        ++state_.sips;
        if (status_ == link_status::sip_lost) {
            message_.format("SIPs from %s again after %.1f s", describe_.c_str(), now_ - state_.last_sip_at);
            status_ = link_status::connected;
        }
        state_.last_sip_at = now_;
        bad_sips_at_last_sip_ = stats_.bad_sips;
        ++new_sips_;
    }

    BORG_COLD void on_transport_closed() noexcept {
        if (status_ == link_status::connecting) {
            fail("the link was closed (%s)", str(transport_.last_error()));
        } else if (status_ == link_status::connected || status_ == link_status::sip_lost) {
            message_.format("the link to %s was closed (%s)", describe_.c_str(), str(transport_.last_error()));
            status_ = link_status::closed;
            phase_ = handshake_phase::none;
        }
    }

    void timers(seconds now) noexcept {
        if (status_ == link_status::connecting) {
            handshake_timers(now);
            return;
        }
        if (status_ == link_status::connected) {
            const seconds since = sip_watch_since();
            if (now - since > opt_.sip_timeout) sips_lost(now, since);
        }
    }

    /// What the SIP watch counts from: the last SIP, or the connection if none came since.
    [[nodiscard]] seconds sip_watch_since() const noexcept {
        return state_.last_sip_at > connected_at_ ? state_.last_sip_at : connected_at_;
    }

    BORG_COLD void handshake_timers(seconds now) noexcept {
        if (now >= connect_deadline_) {
            fail("the handshake did not finish within %.1f s", opt_.connect_timeout);
            return;
        }
        switch (phase_) {
            case handshake_phase::sync0:
            case handshake_phase::sync1:
            case handshake_phase::sync2:
                if (now >= phase_deadline_) {
                    ++stats_.sync_tries;
                    const int k = sync_step();
                    if (++tries_ >= opt_.max_tries) {
                        fail("no answer to SYNC%d after %d tries", k, tries_);
                        append_handshake_noise(error_);
                        message_ = error_;
                        return;
                    }
                    send_sync(0, now);
                }
                return;
            case handshake_phase::opening:
                if (now >= phase_deadline_) open_session();
                return;
            case handshake_phase::closing:
                if (now >= phase_deadline_) {
                    decoder_.reset();
                    send_sync(0, now);
                }
                return;
            case handshake_phase::config:
                if (now >= phase_deadline_) {
                    finish_connect();
                } else if (now >= next_config_at_) {
                    send_command(arcos::command::config, 1);
                    next_config_at_ = now + opt_.config_interval;
                }
                return;
            default: return;
        }
    }

    /// No SIP since `since`: sip_lost, the motors told to stop.
    BORG_COLD void sips_lost(seconds now, seconds since) noexcept {
        status_ = link_status::sip_lost;
        lost_since_ = now;
        ++stats_.sip_losses;
        const bool writable = transport_.is_open();
        if (writable) {
            stop_motors();
            ++stats_.motor_stops;
        }
        message_.format("no SIP from %s for %.1f s: %s", describe_.c_str(), now - since,
                        writable ? "STOP, VEL 0 and RVEL 0 sent" : "the link takes no writes");
        if (stats_.bad_sips != bad_sips_at_last_sip_) {
            message_.append_format(" (%llu SIPs came too short to read)",
                                   static_cast<unsigned long long>(stats_.bad_sips - bad_sips_at_last_sip_));
        }
    }

    // ------------------------------------------------------------ reconnecting

    void reconnect_timers(seconds now) noexcept {
        switch (status_) {
            case link_status::closed:
            case link_status::failed:
                if (!closed_by_us_) begin_reconnect(now);  // why: the message as it is
                return;
            case link_status::sip_lost:
                if (now - lost_since_ >= opt_.reconnect.lost_timeout) {
                    message_.format("no SIP from %s for %.1f s", describe_.c_str(), now - state_.last_sip_at);
                    begin_reconnect(now);
                }
                return;
            case link_status::reconnecting:
                if (now >= next_attempt_at_) attempt(now);
                return;
            default: return;
        }
    }

    /// Waits before the next attempt: first_delay at the start of an
    /// episode, twice the last wait (up to max_delay) after a failed one.
    /// message() says why (the caller put it there) and, after it, when.
    BORG_COLD void begin_reconnect(seconds now) noexcept {
        const auto& r = opt_.reconnect;
        if (!reconnect_episode_) {
            reconnect_episode_ = true;
            reconnect_tries_ = 0;
            reconnect_delay_ = r.first_delay;
        } else {
            reconnect_delay_ = reconnect_delay_ * 2 < r.max_delay ? reconnect_delay_ * 2 : r.max_delay;
        }
        message_.append_format("; reconnecting in %.1f s", reconnect_delay_);
        status_ = link_status::reconnecting;
        phase_ = handshake_phase::none;
        state_.connected = false;
        next_attempt_at_ = now + reconnect_delay_;
        dialing_ = false;
    }

    BORG_COLD void attempt(seconds now) noexcept {
        if (!dialing_) {
            ++reconnect_tries_;
            ++stats_.reconnect_attempts;
        }
        if constexpr (reopenable_transport<Transport>) {
            const reopen_result r = transport_.reopen();
            if (r == reopen_result::in_progress) {
                dialing_ = true;
                return;  // polled again at the next update
            }
            dialing_ = false;
            if (r == reopen_result::failed) {
                message_.format("cannot reopen %s (attempt %u: %s)", describe_.c_str(), reconnect_tries_,
                                str(transport_.last_error()));
                begin_reconnect(now);
                return;
            }
        } else if (!transport_.is_open()) {
            message_.format("the link to %s is closed and this transport cannot be opened again", describe_.c_str());
            begin_reconnect(now);
            return;
        }
        out_head_ = out_size_ = 0;
        start_at(now);
    }

    Transport transport_;
    Clock clock_;
    connection_options opt_;
    text<127> describe_;
    link_status status_ = link_status::idle;
    handshake_phase phase_ = handshake_phase::none;
    error_text error_;
    error_text message_;
    seconds now_ = 0;
    seconds connect_deadline_ = 0;
    seconds phase_deadline_ = 0;
    seconds next_config_at_ = 0;
    seconds connected_at_ = 0;
    int tries_ = 0;
    int restarts_ = 0;
    bool closed_by_us_ = false;  // disconnect(): no reconnecting
    bool reconnect_episode_ = false;
    bool dialing_ = false;       // a reopen under way
    unsigned reconnect_tries_ = 0;
    seconds reconnect_delay_ = 0;
    seconds next_attempt_at_ = 0;
    seconds lost_since_ = 0;
    std::size_t new_sips_ = 0;

    text<63> name_;
    text<63> class_;
    text<63> subclass_;
    const arcos::robot_params* params_ = nullptr;
    std::optional<arcos::packet> config_;  // the last CONFIG that parse_config() read
    std::uint8_t sip_cycle_ = 0;           // its SIP cycle, ms (0: none yet)
    unsigned session_bad_configs_ = 0;
    arcos::decoder_stats handshake_decoder_{};  // the decoder's counts when the handshake began
    std::uint64_t handshake_bytes_ = 0;
    unsigned stale_echoes_ = 0;
    std::uint32_t bad_sips_at_last_sip_ = 0;

    pioneer_state state_{};
    arcos::odometry odometry_{};
    arcos::decoder decoder_{arcos::client_packet_types()};
    connection_stats stats_{};

    std::array<std::uint8_t, output_capacity> out_{};
    std::size_t out_head_ = 0;
    std::size_t out_size_ = 0;
};

}  // namespace borg::body
