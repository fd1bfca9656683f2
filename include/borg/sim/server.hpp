// borg/sim/server.hpp - the robot side of ARCOS for a simulated robot: a
// state machine over bytes, on injected time.
//
//   borg::sim::robot bot{w};
//   borg::sim::arcos_server srv{bot};
//   srv.receive(bytes_from_client);          // any pieces, any time
//   srv.step(0.01);                          // time passes: the robot moves, SIPs are queued
//   n = srv.read(buf, sizeof buf);           // bytes for the client
//
// The same object serves an in-process link (link.hpp) and a TCP socket
// (tcp_server.hpp): it never touches a clock or a file descriptor. It uses
// the codec of borg/body/arcos for framing (decoder), commands
// (parse_command), the SYNC2 reply, the SIP and the CONFIG packet.
//
// As a real ARCOS robot does:
// - Handshake. SYNC0 is echoed (FA FB 03 00 00 00), then SYNC1 (echo
//   FA FB 03 01 00 01), then SYNC2 is answered with the name, "Pioneer" and
//   the subclass ("p3dx-sh"). A SYNC0 at any point of the handshake starts
//   it again (and is echoed); an out-of-order SYNC1 or SYNC2 sends the
//   handshake back to SYNC0 without a reply. Other packets during the
//   handshake are ignored. After SYNC2, 0 / 1 / 2 mean PULSE / OPEN /
//   CLOSE; a 0 before OPEN is taken for a new SYNC0.
// - OPEN (bare, or with an integer, as ARIA sends it) starts the SIP
//   stream: a standard SIP every cycle (100 ms), type 0x33 while moving and
//   0x32 standing, odometry in the subclass's factors, the sonar readings
//   that fit in N <= 200 (those that do not go first in the next SIP), the
//   gripper bits, FLAGS with the motors and sonar bits. The odometry
//   restarts at 0, 0, 0 at OPEN (option).
// - The motors start disabled; ENABLE 1 enables them; motion commands
//   before that are ignored.
// - Commands: PULSE, OPEN, CLOSE, ENABLE, SETA, SETV, SETO, MOVE, ROTATE,
//   SETRV, VEL, HEAD, DHEAD, CONFIG, DCHEAD, RVEL, SETRA, SONAR, STOP,
//   DIGOUT, VEL2, GRIPPER, GRIPPERVAL, GRIPREQUEST, BUMPSTALL (accepted),
//   E_STOP, SIM_SET_POSE, SIM_RESET, SIM_STAT, BATTEST. Integer arguments
//   are read by parse_command (bare forms of OPEN, CLOSE, PULSE, CONFIG,
//   SETO and SIM_STAT work; SETO with three ints sets the odometry to
//   them). Everything else, 62 (BATTERYINFO) included, is ignored and
//   counted.
// - GRIPREQUEST 1 sends one 0xE0 packet (type 1, the DIGIN switches, the
//   grasp time), 2 one after every SIP, 0 stops them; any other value is
//   ignored and counted. (ARIA's simulated laser, which it starts when it
//   believes the robot is a simulator, sends the old SRISim laser setup
//   36 -90, 37 90, 38 50, 35 2 on these command numbers: 37 90 is not a
//   request for gripper packets, which ARIA would then have no handler for.)
// - SIM_STAT (as AMRISim): 1 or bare sends one SIMSTAT (0x62, see
//   borg/body/arcos/sim_stat.hpp) with the true pose, 2 one before every
//   SIP, 0 stops them; other values are ignored and counted. Its three
//   loop intervals are the SIP cycle (the server runs on the time it is
//   given, so a simulated cycle is a cycle of that time); no GPS (quality
//   -1), no odometry error data (flags 0). (AMRISim answers a bare SIM_STAT
//   as SIM_STAT 0, against its manual; this server sends one, as the
//   manual and ARIA's ArCommands say.)
// - CONFIG is answered at once with a full 0x20 packet: the limits in use,
//   non-zero tops, the SIP cycle, the watchdog time, a gripper, and the
//   serial number (option; "pioneer-sim"). The serial is not "SIM", nor
//   the name "MobileSim", on purpose: ARIA's ArRobotConnector takes either
//   for a simulator and then starts a simulated laser (ArSimulatedLaser)
//   that sends the old laser commands and waits 30 s for laser packets,
//   and pioneer-sim has no laser.
// - Watchdog: with no client packet for 2 s (option) the robot brakes to a
//   stop; the next packet lets it resume its set points.
// - CLOSE stops the stream, disables the motors, and resets the limits
//   and the sonar to their defaults; the handshake starts again. The
//   transport learns it from the `closed` event (a TCP server then hangs up).
// - Faults (server_options::fault, none by default), a link cut at a
//   chosen moment: the K-th SIP of a session queued only in part (its first
//   half of bytes), or the N-th receipt of a named command (command_name())
//   with nothing queued after it. Then the server queues and reads nothing
//   more (link_cut(), cut(), the `link_cut` event) until disconnect(); the
//   transport closes the connection (fd_session.hpp).
//
// No allocation, no exceptions. The robot must outlive the server.
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>

#include "borg/body/arcos/commands.hpp"
#include "borg/body/arcos/config_packet.hpp"
#include "borg/body/arcos/decoder.hpp"
#include "borg/body/arcos/identity.hpp"
#include "borg/body/arcos/packet.hpp"
#include "borg/body/arcos/sim_stat.hpp"
#include "borg/body/arcos/sip_encoder.hpp"
#include "borg/sim/geometry.hpp"
#include "borg/sim/robot.hpp"
#include "borg/time.hpp"

namespace borg::sim {

/// A deterministic link cut, for testing a client at the worst moment
/// (pioneer-sim --cut-mid-sip, --cut-after-command). Counts are per
/// session: SIPs from the session's OPEN (as --log-sips numbers them),
/// commands from the client's arrival (disconnect()). At the cut the server
/// queues nothing more, reads nothing more, and raises server_event::link_cut;
/// the transport then sends what was queued before the cut and closes the
/// connection (fd_session). One cut per session at most.
struct fault_options {
    /// The K-th SIP of the session (from 1) is queued only in part, its first
    /// half of bytes, and the link is cut after them; 0: never.
    std::uint32_t cut_mid_sip = 0;
    /// A command's name (command_name(): "GRIPPER", "VEL", "OPEN", "SYNC2"):
    /// right after its `cut_after_count`-th receipt (from 1) the link is cut,
    /// before anything else is queued (the robot acts on the command; its
    /// reply, if any, is not sent). Empty, or not a command name: never.
    std::string_view cut_after_command{};
    std::uint32_t cut_after_count = 1;
};

struct server_options {
    /// The name in the SYNC2 reply and the CONFIG packet (at most 63 characters).
    std::string_view name = "pioneer-sim";
    /// The serial number in the CONFIG packet (at most 63 characters; "SIM"
    /// makes ARIA look for a simulated laser, see above).
    std::string_view serial = "pioneer-sim";
    seconds cycle = 0.1;      // the SIP cycle, s
    seconds watchdog = 2.0;   // s without a client packet before the robot stops; 0: never
    body::arcos::sip_layout layout = body::arcos::sip_layout::arcos;
    std::size_t sip_limit = body::arcos::safe_count;  // the largest count N of a SIP
    bool reset_odometry_on_open = true;
    fault_options fault{};    // a deterministic link cut (none by default)
};

/// Where the session is.
enum class server_state : std::uint8_t {
    sync0,  // waiting for SYNC0 (no session)
    sync1,  // SYNC0 echoed, waiting for SYNC1
    sync2,  // SYNC1 echoed, waiting for SYNC2
    ready,  // SYNC2 answered, waiting for OPEN
    open,   // SIPs flowing
};

[[nodiscard]] constexpr std::string_view to_string(server_state s) noexcept {
    switch (s) {
        case server_state::sync0: return "sync0";
        case server_state::sync1: return "sync1";
        case server_state::sync2: return "sync2";
        case server_state::ready: return "ready";
        case server_state::open: return "open";
    }
    return "?";
}

/// The name of a client command as the server reads it in state `at`
/// ("SYNC0" .. "SYNC2" for 0 .. 2 in the handshake, "PULSE", "OPEN",
/// "CLOSE" after it; "VEL", "GRIPPER", ...); "" for a number it does not
/// know. pioneer-sim's --log-commands prints these, and a fault names its
/// command with them (fault_options::cut_after_command).
[[nodiscard]] constexpr std::string_view command_name(std::uint8_t n, server_state at) noexcept {
    const bool handshake = at == server_state::sync0 || at == server_state::sync1 || at == server_state::sync2;
    switch (n) {
        case 0: return handshake ? "SYNC0" : "PULSE";
        case 1: return handshake ? "SYNC1" : "OPEN";
        case 2: return handshake ? "SYNC2" : "CLOSE";
        default: break;
    }
    using c = body::arcos::command;
    switch (static_cast<c>(n)) {
        case c::polling: return "POLLING";
        case c::enable: return "ENABLE";
        case c::seta: return "SETA";
        case c::setv: return "SETV";
        case c::seto: return "SETO";
        case c::move: return "MOVE";
        case c::rotate: return "ROTATE";
        case c::setrv: return "SETRV";
        case c::vel: return "VEL";
        case c::head: return "HEAD";
        case c::dhead: return "DHEAD";
        case c::say: return "SAY";
        case c::joyinfo: return "JOYINFO";
        case c::config: return "CONFIG";
        case c::encoder: return "ENCODER";
        case c::rvel: return "RVEL";
        case c::dchead: return "DCHEAD";
        case c::setra: return "SETRA";
        case c::sonar: return "SONAR";
        case c::stop: return "STOP";
        case c::digout: return "DIGOUT";
        case c::vel2: return "VEL2";
        case c::gripper: return "GRIPPER";
        case c::gripperval: return "GRIPPERVAL";
        case c::griprequest: return "GRIPREQUEST";
        case c::iorequest: return "IOREQUEST";
        case c::bumpstall: return "BUMPSTALL";
        case c::sonarcycle: return "SONARCYCLE";
        case c::e_stop: return "E_STOP";
        case c::batteryinfo: return "BATTERYINFO";
        case c::sim_set_pose: return "SIM_SET_POSE";
        case c::sim_reset: return "SIM_RESET";
        case c::battest: return "BATTEST";
        default: return "";
    }
}

/// Whether `name` is one command_name() gives (in some state).
[[nodiscard]] constexpr bool is_command_name(std::string_view name) noexcept {
    if (name.empty()) return false;
    for (unsigned n = 0; n != 256; ++n) {
        const auto b = static_cast<std::uint8_t>(n);
        if (command_name(b, server_state::sync0) == name || command_name(b, server_state::open) == name) return true;
    }
    return false;
}

/// What a fault cut, for its log line (arcos_server::cut()).
struct cut_report {
    enum class kind : std::uint8_t { none, mid_sip, after_command };
    kind what = kind::none;
    std::uint32_t sip = 0;             // mid_sip: the SIP's number in the session
    std::size_t sip_bytes = 0;         // mid_sip: its length on the wire
    std::size_t bytes_queued = 0;      // mid_sip: how many of them were queued (the first half)
    std::string_view command{};        // after_command: its name
    std::uint32_t receipts = 0;        // after_command: its receipts in the session (the cut at this one)
    std::int16_t value = 0;            // after_command: its integer argument, if it had one
    bool has_value = false;
    std::uint32_t sips_before = 0;     // SIPs queued whole in the session before the cut
    std::int64_t at_ns = 0;            // server time of the cut
};

/// Things that happened, as bits; arcos_server::take_events() collects them.
namespace server_event {
inline constexpr std::uint32_t sync0 = 1u << 0;             // SYNC0 echoed
inline constexpr std::uint32_t sync1 = 1u << 1;             // SYNC1 echoed
inline constexpr std::uint32_t sync2 = 1u << 2;             // SYNC2 answered: handshake done
inline constexpr std::uint32_t restart = 1u << 3;           // an out-of-order SYNC reset the handshake
inline constexpr std::uint32_t opened = 1u << 4;            // OPEN: SIPs start
inline constexpr std::uint32_t closed = 1u << 5;            // CLOSE: the session ended
inline constexpr std::uint32_t watchdog_expired = 1u << 6;  // no packet for the watchdog time: stopping
inline constexpr std::uint32_t watchdog_resumed = 1u << 7;  // packets again: set points resume
inline constexpr std::uint32_t motors_on = 1u << 8;
inline constexpr std::uint32_t motors_off = 1u << 9;
inline constexpr std::uint32_t config_sent = 1u << 10;
inline constexpr std::uint32_t output_overflow = 1u << 11;  // a packet did not fit the output queue
inline constexpr std::uint32_t link_cut = 1u << 12;         // a fault cut the link (cut()); nothing more is queued
}  // namespace server_event

struct server_stats {
    std::uint64_t packets = 0;           // good packets received
    std::uint64_t sips = 0;              // SIPs queued
    std::uint64_t ignored = 0;           // packets ignored (handshake noise, missing arguments)
    std::uint64_t unknown = 0;           // commands not handled (62 included)
    std::uint64_t sim_stats = 0;         // SIMSTAT packets queued
    std::uint64_t output_dropped = 0;    // packets that did not fit the output queue
    std::uint64_t sessions = 0;          // OPENs
};

class arcos_server {
public:
    static constexpr std::size_t output_capacity = 8192;
    static constexpr std::size_t max_name = 63;
    static constexpr std::uint8_t gripper_packet_type = 0xE0;
    static constexpr std::uint8_t sim_stat_packet_type = body::arcos::sim_stat_packet_type;
    using observer_fn = void (*)(void* context, const body::arcos::client_command& c, server_state at);

    explicit arcos_server(robot& bot, const server_options& o = {}) noexcept : bot_(&bot), opt_(o) {
        const std::string_view n = o.name.substr(0, max_name);
        for (std::size_t i = 0; i != n.size(); ++i) name_[i] = n[i] == '\0' ? '?' : n[i];
        opt_.name = {name_.data(), n.size()};
        const std::string_view sn = o.serial.substr(0, max_name);
        for (std::size_t i = 0; i != sn.size(); ++i) serial_[i] = sn[i] == '\0' ? '?' : sn[i];
        opt_.serial = {serial_.data(), sn.size()};
        const std::string_view fc = o.fault.cut_after_command;
        const bool fc_ok = is_command_name(fc) && fc.size() < fault_command_.size();
        for (std::size_t i = 0; fc_ok && i != fc.size(); ++i) fault_command_[i] = fc[i];
        opt_.fault.cut_after_command = {fault_command_.data(), fc_ok ? fc.size() : 0};
        if (opt_.fault.cut_after_count == 0) opt_.fault.cut_after_command = {};
        cycle_ns_ = to_ns(o.cycle);
        if (cycle_ns_ <= 0) cycle_ns_ = 100'000'000;
        watchdog_ns_ = o.watchdog > 0 ? to_ns(o.watchdog) : 0;
    }
    arcos_server(const arcos_server&) = delete;
    arcos_server& operator=(const arcos_server&) = delete;

    // ------------------------------------------------------------ bytes in

    /// Bytes from the client, arrived now.
    void receive(body::arcos::byte_span bytes) noexcept {
        if (link_cut()) return;  // the link is gone: nothing arrives
        decoder_.feed(bytes, now(), [this](body::arcos::packet_view p) { on_packet(p); });
    }
    /// receive() in the shape of a transport: takes all n bytes.
    std::size_t write(const std::uint8_t* data, std::size_t n) noexcept {
        if (data && n) receive({data, n});
        return n;
    }

    // ------------------------------------------------------------ bytes out

    /// Bytes queued for the client.
    [[nodiscard]] std::size_t pending() const noexcept { return out_size_; }
    /// The first queued bytes that lie in one piece (empty if none).
    [[nodiscard]] body::arcos::byte_span peek() const noexcept {
        const std::size_t first = out_size_ < output_capacity - out_head_ ? out_size_ : output_capacity - out_head_;
        return {out_.data() + out_head_, first};
    }
    /// Drops the first n queued bytes (after they were sent).
    void consume(std::size_t n) noexcept {
        if (n > out_size_) n = out_size_;
        out_head_ = (out_head_ + n) % output_capacity;
        out_size_ -= n;
        if (out_size_ == 0) out_head_ = 0;
    }
    /// Takes up to n queued bytes.
    std::size_t read(std::uint8_t* out, std::size_t n) noexcept {
        std::size_t done = 0;
        while (done < n && out_size_ != 0) {
            const auto chunk = peek();
            const std::size_t k = chunk.size() < n - done ? chunk.size() : n - done;
            for (std::size_t i = 0; i != k; ++i) out[done + i] = chunk[i];
            consume(k);
            done += k;
        }
        return done;
    }

    // ------------------------------------------------------------ time

    /// Time passes: the robot moves, SIPs fall due, the watchdog counts.
    void step(seconds dt) noexcept {
        if (!(dt > 0) || !std::isfinite(dt) || dt > 1e6) return;
        step_ns(to_ns(dt));
    }
    void step_ns(std::int64_t ns) noexcept {
        while (ns > 0) {
            std::int64_t chunk = ns;
            if (state_ == server_state::open && next_sip_ns_ - now_ns_ < chunk) chunk = next_sip_ns_ - now_ns_;
            if (watchdog_armed() && !watchdog_expired_) {
                const std::int64_t left = last_packet_ns_ + watchdog_ns_ - now_ns_;
                if (left > 0 && left < chunk) chunk = left;
            }
            if (chunk < 0) chunk = 0;
            bot_->advance_ns(chunk);
            now_ns_ += chunk;
            ns -= chunk;
            check_watchdog();
            if (state_ == server_state::open && now_ns_ >= next_sip_ns_) {
                send_sip();
                next_sip_ns_ += cycle_ns_;
            }
        }
        decoder_.poll(now(), [this](body::arcos::packet_view p) { on_packet(p); });
    }
    /// Server time, s since it was made.
    [[nodiscard]] seconds now() const noexcept { return static_cast<double>(now_ns_) / 1e9; }
    [[nodiscard]] std::int64_t now_ns() const noexcept { return now_ns_; }
    /// How long until the next SIP is due (a full cycle when not open), s.
    [[nodiscard]] seconds until_next_cycle() const noexcept {
        const std::int64_t left = state_ == server_state::open ? next_sip_ns_ - now_ns_ : cycle_ns_;
        return left > 0 ? static_cast<double>(left) / 1e9 : 0.0;
    }
    [[nodiscard]] seconds cycle() const noexcept { return static_cast<double>(cycle_ns_) / 1e9; }

    // ------------------------------------------------------------ session

    /// The transport lost its client: the session ends as with CLOSE, and
    /// bytes in flight either way are dropped.
    void disconnect() noexcept {
        end_session();
        decoder_.reset();
        out_head_ = out_size_ = 0;
        cut_ = {};
        session_sips_ = 0;
        command_receipts_ = 0;
    }

    /// Whether a fault (server_options::fault) cut the link in this session,
    /// and what it cut; from then on nothing is queued or read until
    /// disconnect() starts the next session.
    [[nodiscard]] bool link_cut() const noexcept { return cut_.what != cut_report::kind::none; }
    [[nodiscard]] const cut_report& cut() const noexcept { return cut_; }

    [[nodiscard]] server_state state() const noexcept { return state_; }
    [[nodiscard]] bool is_open() const noexcept { return state_ == server_state::open; }
    [[nodiscard]] bool watchdog_expired() const noexcept { return watchdog_expired_; }
    /// The events since the last call (server_event bits).
    std::uint32_t take_events() noexcept {
        const std::uint32_t e = events_;
        events_ = 0;
        return e;
    }
    [[nodiscard]] const server_stats& stats() const noexcept { return stats_; }
    [[nodiscard]] const body::arcos::decoder_stats& decoder_stats() const noexcept { return decoder_.stats(); }
    [[nodiscard]] robot& bot() noexcept { return *bot_; }
    [[nodiscard]] const robot& bot() const noexcept { return *bot_; }
    [[nodiscard]] const server_options& options() const noexcept { return opt_; }
    [[nodiscard]] std::string_view name() const noexcept { return opt_.name; }
    [[nodiscard]] body::arcos::bumpstall_mode bumpstall() const noexcept { return bumpstall_; }

    /// Called with every packet received (parsed as a command) and the
    /// state it arrived in; for logging.
    void set_observer(observer_fn fn, void* context) noexcept {
        observer_ = fn;
        observer_context_ = context;
    }

    /// The CONFIG packet as the robot would send it now.
    [[nodiscard]] body::arcos::packet config_packet() const noexcept {
        body::arcos::robot_config c;
        const auto& p = bot_->params();
        const auto& l = bot_->limits();
        const auto& t = bot_->tops();
        const auto u16 = [](double v) {
            const double r = std::round(v);
            return static_cast<std::uint16_t>(r < 0 ? 0 : (r > 65535 ? 65535 : r));
        };
        c.subclass = p.subclass;
        c.serial = opt_.serial;
        c.name = opt_.name;
        c.rot_vel_top = u16(t.rot_vel * rad_to_deg);
        c.trans_vel_top = u16(t.trans_vel * 1000.0);
        c.rot_acc_top = u16(t.rot_acc * rad_to_deg);
        c.trans_acc_top = u16(t.trans_acc * 1000.0);
        const std::int64_t cycle_ms = cycle_ns_ / 1'000'000;
        c.sip_cycle = static_cast<std::uint8_t>(cycle_ms > 255 ? 255 : cycle_ms);
        c.has_gripper = 1;
        c.front_sonar = 1;
        c.rear_sonar = 1;
        const std::int64_t wd_ms = watchdog_ns_ / 1'000'000;
        c.watchdog = static_cast<std::uint16_t>(wd_ms > 65535 ? 65535 : wd_ms);
        c.rot_vel_max = u16(l.rot_vel_max * rad_to_deg);
        c.trans_vel_max = u16(l.trans_vel_max * 1000.0);
        c.rot_accel = u16(l.rot_accel * rad_to_deg);
        c.rot_decel = u16(l.rot_decel * rad_to_deg);
        c.trans_accel = u16(l.trans_accel * 1000.0);
        c.trans_decel = u16(l.trans_decel * 1000.0);
        c.front_bumps = p.front_bumpers;
        c.rear_bumps = p.rear_bumpers;
        c.firmware_version = "pioneer-sim";
        if (auto pkt = body::arcos::encode_config(c)) return *pkt;
        c.name = "pioneer-sim";  // cannot happen with names and serials of at most 63 characters
        c.serial = "pioneer-sim";
        return *body::arcos::encode_config(c);
    }

    /// The SIMSTAT fields as the server would send them now: the true pose.
    [[nodiscard]] body::arcos::sim_stat sim_stat() const noexcept {
        const auto ms16 = [](std::int64_t ns) {
            const std::int64_t ms = (ns + 500'000) / 1'000'000;
            return static_cast<std::uint16_t>(ms < 0 ? 0 : (ms > 65535 ? 65535 : ms));
        };
        const auto i32 = [](double v) {
            const double r = std::round(v);
            if (!(r == r)) return std::int32_t{0};
            return static_cast<std::int32_t>(r < -2147483647.0 ? -2147483647.0 : (r > 2147483647.0 ? 2147483647.0 : r));
        };
        const pose2& t = bot_->true_pose();
        double th = std::remainder(std::round(t.th * rad_to_deg), 360.0);
        if (th == -180.0) th = 180.0;
        body::arcos::sim_stat s;
        s.sim_interval_ms = ms16(cycle_ns_);
        s.real_interval_ms = ms16(cycle_ns_);
        s.last_interval_ms = ms16(cycle_ns_);
        s.x_mm = i32(t.x * 1000.0);
        s.y_mm = i32(t.y * 1000.0);
        s.th_deg = i32(th);
        s.has_gps = true;  // written, quality -1: no simulated GPS
        s.has_odometry_error = true;  // written, flag clear: no data
        return s;
    }

private:
    [[nodiscard]] static std::int64_t to_ns(seconds s) noexcept {
        if (!(s > 0) || !std::isfinite(s)) return 0;
        if (s > 1e6) s = 1e6;
        return static_cast<std::int64_t>(std::llround(s * 1e9));
    }
    [[nodiscard]] bool watchdog_armed() const noexcept { return watchdog_ns_ > 0 && state_ == server_state::open; }

    void check_watchdog() noexcept {
        if (!watchdog_armed() || watchdog_expired_) return;
        if (now_ns_ - last_packet_ns_ >= watchdog_ns_) {
            watchdog_expired_ = true;
            bot_->hold(true);
            events_ |= server_event::watchdog_expired;
        }
    }

    void on_packet(body::arcos::packet_view p) noexcept {
        if (link_cut()) return;
        ++stats_.packets;
        last_packet_ns_ = now_ns_;
        if (watchdog_expired_) {
            watchdog_expired_ = false;
            bot_->hold(false);
            events_ |= server_event::watchdog_resumed;
        }
        const body::arcos::client_command c = body::arcos::parse_command(p);
        if (observer_) observer_(observer_context_, c, state_);
        const std::string_view fault_command = opt_.fault.cut_after_command;
        if (!fault_command.empty() && command_name(c.number, state_) == fault_command &&
            ++command_receipts_ == opt_.fault.cut_after_count) {
            // Cut now: the robot still acts on the command, but what it
            // would answer is not queued (send() drops it).
            cut_.what = cut_report::kind::after_command;
            cut_.command = fault_command;
            cut_.receipts = command_receipts_;
            cut_.has_value = c.has_int;
            cut_.value = c.has_int ? c.value : std::int16_t{0};
            cut_.sips_before = session_sips_;
            cut_.at_ns = now_ns_;
            events_ |= server_event::link_cut;
        }
        switch (state_) {
            case server_state::sync0:
            case server_state::sync1:
            case server_state::sync2: handshake(c); return;
            case server_state::ready:
            case server_state::open: command(c); return;
        }
    }

    void handshake(const body::arcos::client_command& c) noexcept {
        if (c.number > 2) {
            ++stats_.ignored;
            return;
        }
        if (c.number == 0) {
            if (state_ != server_state::sync0) events_ |= server_event::restart;
            send(body::arcos::sync_echo(0));
            state_ = server_state::sync1;
            events_ |= server_event::sync0;
            return;
        }
        const std::uint8_t expected = state_ == server_state::sync1 ? 1 : (state_ == server_state::sync2 ? 2 : 0);
        if (c.number != expected) {
            if (state_ != server_state::sync0) events_ |= server_event::restart;
            state_ = server_state::sync0;
            return;
        }
        if (c.number == 1) {
            send(body::arcos::sync_echo(1));
            state_ = server_state::sync2;
            events_ |= server_event::sync1;
            return;
        }
        const auto reply = body::arcos::encode_sync2_reply(opt_.name, bot_->params().subclass);
        if (reply) send(*reply);
        state_ = server_state::ready;
        events_ |= server_event::sync2;
    }

    void command(const body::arcos::client_command& c) noexcept {
        using body::arcos::command;
        auto& b = *bot_;
        const bool has = c.has_int;
        const double v = c.value;
        const auto need = [&]() {
            if (!has) ++stats_.ignored;
            return has;
        };
        switch (c.command()) {
            case command::pulse:
                if (state_ == server_state::ready) {
                    // Before OPEN a 0 is a client starting the handshake again.
                    state_ = server_state::sync0;
                    handshake(c);
                }
                return;
            case command::open:
                if (state_ == server_state::ready) {
                    state_ = server_state::open;
                    next_sip_ns_ = now_ns_ + cycle_ns_;
                    last_packet_ns_ = now_ns_;
                    session_sips_ = 0;
                    if (opt_.reset_odometry_on_open) b.set_odometry();
                    ++stats_.sessions;
                    events_ |= server_event::opened;
                }
                return;
            case command::close:
                end_session();
                events_ |= server_event::closed;
                return;
            case command::enable:
                if (!need()) return;
                if ((c.value != 0) != b.motors_enabled()) {
                    events_ |= c.value != 0 ? server_event::motors_on : server_event::motors_off;
                }
                b.enable_motors(c.value != 0);
                return;
            case command::seta:
                if (need()) b.set_trans_accel(v / 1000.0);
                return;
            case command::setv:
                if (need()) b.set_max_velocity(v / 1000.0);
                return;
            case command::seto: {
                const auto p = body::arcos::seto_pose(c);
                b.set_odometry({p.x / 1000.0, p.y / 1000.0, p.th * deg_to_rad});
                return;
            }
            case command::move:
                if (need()) b.move_by(v / 1000.0);
                return;
            case command::rotate:
            case command::rvel:
                if (need()) b.set_rot_velocity(v * deg_to_rad);
                return;
            case command::setrv:
                if (need()) b.set_max_rot_velocity(v * deg_to_rad);
                return;
            case command::vel:
                if (need()) b.set_velocity(v / 1000.0);
                return;
            case command::head:
                if (need()) b.set_heading(v * deg_to_rad);
                return;
            case command::dhead:
                if (need()) b.turn_by(v * deg_to_rad);
                return;
            case command::dchead:
                if (need()) {
                    const double base = b.rotation() == rotation_mode::heading && !b.wheel_mode() ? b.heading_target()
                                                                                                 : b.odometry().th;
                    b.set_heading(base + v * deg_to_rad);
                }
                return;
            case command::config:
                send(config_packet());
                events_ |= server_event::config_sent;
                return;
            case command::setra:
                if (need()) b.set_rot_accel(v * deg_to_rad);
                return;
            case command::sonar:
                if (need()) b.set_sonar(c.value != 0);
                return;
            case command::stop: b.stop(); return;
            case command::e_stop: b.e_stop(); return;
            case command::digout:
                if (need()) {
                    const auto bits = static_cast<std::uint16_t>(c.value);
                    b.set_digout(static_cast<std::uint8_t>(bits >> 8), static_cast<std::uint8_t>(bits & 0xFF));
                }
                return;
            case command::vel2:
                if (const auto w = body::arcos::vel2_of(c, b.params().vel2_divisor)) {
                    b.set_wheel_velocities(w->left / 1000.0, w->right / 1000.0);
                } else {
                    ++stats_.ignored;
                }
                return;
            case command::gripper:
                if (!need()) return;
                if ((c.value >= 1 && c.value <= 8) || c.value == 15 || c.value == 16 || c.value == 17) {
                    b.gripper(static_cast<body::arcos::gripper_command>(c.value));
                } else {
                    ++stats_.ignored;
                }
                return;
            case command::gripperval:
                if (need()) b.gripper_value(c.value);
                return;
            case command::griprequest:
                if (!need()) return;
                if (c.value < 0 || c.value > 2) {
                    ++stats_.ignored;
                    return;
                }
                grip_packets_ = c.value == 2;
                if (c.value == 1) send_gripper_packet();
                return;
            case command::bumpstall:
                if (need() && c.value >= 0 && c.value <= 3) bumpstall_ = static_cast<body::arcos::bumpstall_mode>(c.value);
                return;
            case command::sim_set_pose:
                if (const auto p = body::arcos::sim_set_pose_of(c)) {
                    b.set_true_pose({p->x / 1000.0, p->y / 1000.0, p->th * deg_to_rad});
                } else {
                    ++stats_.ignored;
                }
                return;
            case command::sim_reset:
                b.set_true_pose(b.world_map().start);
                b.set_odometry();
                return;
            case command::sim_stat: {
                const std::int16_t v2 = c.int_or(1);
                if (v2 < 0 || v2 > 2) {
                    ++stats_.ignored;
                    return;
                }
                sim_stat_packets_ = v2 == 2;
                if (v2 == 1) send_sim_stat();
                return;
            }
            case command::battest:
                if (need()) b.set_battery_override(c.value > 0 ? v / 10.0 : 0.0);
                return;
            default: ++stats_.unknown; return;
        }
    }

    void end_session() noexcept {
        state_ = server_state::sync0;
        auto& b = *bot_;
        b.enable_motors(false);
        b.hold(false);
        b.reset_limits();
        b.set_sonar(true);
        watchdog_expired_ = false;
        grip_packets_ = false;
        sim_stat_packets_ = false;
        bumpstall_ = body::arcos::bumpstall_mode::both;
        sonar_cursor_ = 0;
    }

    void send_sip() noexcept {
        if (link_cut()) return;
        auto& b = *bot_;
        b.update_sonar();
        std::array<body::arcos::sonar_out, robot::max_sonar> list{};
        std::size_t n = 0;
        const std::size_t count = b.sonar_count();
        if (b.sonar_on() && count != 0) {
            for (std::size_t k = 0; k != count; ++k) {
                const std::size_t i = (sonar_cursor_ + k) % count;
                list[n++] = {static_cast<std::uint8_t>(i), b.sonar_range(i)};
            }
        }
        if (sim_stat_packets_) send_sim_stat();  // before the SIP, as AMRISim sends it
        const auto e = body::arcos::encode_sip(b.report(), b.params(), {list.data(), n}, opt_.layout, opt_.sip_limit);
        if (e.pkt.empty()) return;
        ++session_sips_;
        if (opt_.fault.cut_mid_sip != 0 && session_sips_ == opt_.fault.cut_mid_sip) {
            // The fault: the first half of this SIP's bytes, then the cut.
            const auto w = e.pkt.wire();
            send_bytes(w.first(w.size() / 2));  // before the cut, which stops every send
            cut_.what = cut_report::kind::mid_sip;
            cut_.sip = session_sips_;
            cut_.sip_bytes = w.size();
            cut_.bytes_queued = w.size() / 2;
            cut_.sips_before = session_sips_ - 1;
            cut_.at_ns = now_ns_;
            events_ |= server_event::link_cut;
            return;
        }
        send(e.pkt);
        ++stats_.sips;
        if (count != 0) sonar_cursor_ = (sonar_cursor_ + e.sonar_sent) % count;
        if (grip_packets_) send_gripper_packet();
    }

    void send_gripper_packet() noexcept {
        const auto p = body::arcos::packet_writer{gripper_packet_type}
                           .u8(1)  // gripper type: user I/O (the DIGIN bits of the SIP)
                           .u8(bot_->digin_bits())
                           .u8(bot_->grasp_time())
                           .finish();
        if (p) send(*p);
    }

    void send_sim_stat() noexcept {
        send(body::arcos::encode_sim_stat(sim_stat()));
        ++stats_.sim_stats;
    }

    void send(const body::arcos::packet& p) noexcept { send_bytes(p.wire()); }

    void send_bytes(body::arcos::byte_span w) noexcept {
        if (link_cut()) return;  // cut: nothing more goes out
        if (w.size() > output_capacity - out_size_) {
            ++stats_.output_dropped;
            events_ |= server_event::output_overflow;
            return;
        }
        std::size_t tail = (out_head_ + out_size_) % output_capacity;
        for (const std::uint8_t byte : w) {
            out_[tail] = byte;
            tail = (tail + 1) % output_capacity;
        }
        out_size_ += w.size();
    }

    robot* bot_;
    server_options opt_;
    std::array<char, max_name + 1> name_{};
    std::array<char, max_name + 1> serial_{};
    std::array<char, 24> fault_command_{};
    std::int64_t cycle_ns_ = 100'000'000;
    std::int64_t watchdog_ns_ = 2'000'000'000;

    server_state state_ = server_state::sync0;
    std::int64_t now_ns_ = 0;
    std::int64_t next_sip_ns_ = 0;
    std::int64_t last_packet_ns_ = 0;
    bool watchdog_expired_ = false;
    bool grip_packets_ = false;
    bool sim_stat_packets_ = false;
    body::arcos::bumpstall_mode bumpstall_ = body::arcos::bumpstall_mode::both;
    std::size_t sonar_cursor_ = 0;
    std::uint32_t session_sips_ = 0;      // SIPs queued since the session's OPEN (the cut one included)
    std::uint32_t command_receipts_ = 0;  // receipts of the fault's command since the client came
    cut_report cut_{};
    std::uint32_t events_ = 0;
    server_stats stats_{};
    observer_fn observer_ = nullptr;
    void* observer_context_ = nullptr;

    body::arcos::decoder decoder_{};
    std::array<std::uint8_t, output_capacity> out_{};
    std::size_t out_head_ = 0;
    std::size_t out_size_ = 0;
};

}  // namespace borg::sim
