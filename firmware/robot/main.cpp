// The robot firmware: the demo's fetch-the-cup task (examples/fetch_cup) on
// a Cortex-M4, driving a Pioneer on the board's serial port, closed loop,
// with perception from the robot's SIPs only.
//
//   qemu-system-arm -M mps2-an386 -nographic -monitor none
//       -semihosting-config enable=on,target=native
//       -serial tcp:127.0.0.1:8101 -kernel robot.elf    # pioneer-sim --world sim/worlds/apartment.world
//
// The behaviors are firmware/robot/behaviors.config with
// config/pioneer.config. The Pioneer client is borg/body's, unchanged, over
// firmware::uart_transport on the board's clock (uart_transport.hpp). The
// program connects (the handshake), updates the body when bytes came or
// its timers are due (body_controller::next_due()), sleeping between
// interrupts, and ticks the behaviors after each SIP (10 Hz; every 0.15 s
// if none came), as the host demo does, or at a fixed rate chosen on its
// command line (board::command_line(); on QEMU -append "--tick-hz 5"):
// --tick-hz N, N from 1 to 100, ticks every 1/N s by the board clock (late
// by more than a period: the next one period on, no burst), the body still
// updated in between; 0, or no argument, is after each SIP. The first
// console line says which. Perception: the pose is the
// odometry from the apartment's start pose; the robot is at a location
// within 0.2 m of it; the cup is held when the paddles are closed with the
// inner beam broken. The apartment's locations and walls are constants
// below (sim/worlds/apartment.world; there is no file system). The
// implementations are the host demo's, the same code:
// examples/fetch_cup/implementations.hpp (with the apartment's doors).
//
// The console (semihosting) gets one line per link status change and per
// behavior start, finish, failure, exception and stop, then a summary. Exit
// status: 0 the cup reached the kitchen (the task finished and the pose is
// within 0.6 m of it), 1 the task failed (or 300 s passed), 2 the handshake
// failed, 3 the link was lost during the task (no SIP for 2 s: the
// connection sent STOP, VEL 0 and RVEL 0, and nothing but ENABLE 0 and
// CLOSE follows; the last line says how many motion commands went out
// after the stop: none), 4 the command line was refused (an unknown
// argument, --tick-hz without a value or not 0 to 100: one line says what
// and at which column; the board's fault handlers exit 4 too, after their
// "board: hard fault" line). No heap, no exceptions, no RTTI; every object
// is static.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdarg>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <numbers>
#include <optional>
#include <span>

#include "behaviors.hpp"

#include <borg/body/body_controller.hpp>
#include <borg/executive.hpp>
#include <borg/sim/geometry.hpp>

#include "board/board.hpp"
#include "measure.hpp"
#include "uart_transport.hpp"

using namespace borg::body::actions;

namespace {

using connection = borg::body::pioneer_connection<firmware::uart_transport, firmware::board_clock>;
using controller = borg::body::body_controller<firmware::uart_transport, 1, firmware::board_clock>;

// ------------------------------------------------------------ the console

__attribute__((format(printf, 1, 2))) void say(const char* fmt, ...) {
    char line[320];
    va_list args;
    va_start(args, fmt);
    std::vsnprintf(line, sizeof line, fmt, args);
    va_end(args);
    board::console(line);
}

// ------------------------------------------------------------ the apartment (sim/worlds/apartment.world)

using borg::sim::segment;
using borg::sim::vec2;

struct start_pose {
    double x = 1.0, y = 1.0, th = 0.0;
} constexpr start;

/// Where each robot::location is, in the order of the enumeration.
constexpr std::array<vec2, 4> location_at = {{
    {1.0, 1.0},   // hallway
    {2.0, 4.5},   // kitchen
    {6.5, 3.0},   // living room
    {6.5, 3.85},  // table (facing north there, the cup is between the paddles)
}};
static_assert(borg::enumeration_traits<robot::location>::names.size() == location_at.size(),
              "firmware/robot: one position per location of behaviors.config");

constexpr vec2 kitchen = location_at[static_cast<std::size_t>(robot::location::kitchen)];

/// The walls and the furniture's edges (boxes as their four sides).
constexpr std::array<segment, 10 + 6 * 4> apartment_walls = [] {
    std::array<segment, 10 + 6 * 4> w{};
    std::size_t n = 0;
    for (const segment s : {segment{{0, 0}, {9, 0}}, segment{{9, 0}, {9, 7}}, segment{{9, 7}, {0, 7}},
                            segment{{0, 7}, {0, 0}}, segment{{0, 2}, {1.5, 2}}, segment{{2.5, 2}, {4, 2}},
                            segment{{4, 2}, {6.0, 2}}, segment{{7.2, 2}, {9, 2}}, segment{{4, 2}, {4, 4}},
                            segment{{4, 5}, {4, 7}}})
        w[n++] = s;
    constexpr double boxes[6][4] = {{0, 6.4, 3, 7},           {8.2, 3.0, 9, 5.5},       {5.90, 4.40, 5.95, 4.45},
                                    {7.05, 4.40, 7.10, 4.45}, {5.90, 5.15, 5.95, 5.20}, {7.05, 5.15, 7.10, 5.20}};
    for (const auto& b : boxes) {
        w[n++] = {{b[0], b[1]}, {b[2], b[1]}};
        w[n++] = {{b[2], b[1]}, {b[2], b[3]}};
        w[n++] = {{b[2], b[3]}, {b[0], b[3]}};
        w[n++] = {{b[0], b[3]}, {b[0], b[1]}};
    }
    return w;
}();

}  // namespace

// ------------------------------------------------------------ the body

/// What the implementations drive: the Pioneer on the serial port, and the
/// apartment's map (the body examples/fetch_cup/implementations.hpp asks for).
struct robot_body {
    borg::body::pioneer_unit<firmware::uart_transport, firmware::board_clock>* unit = nullptr;
    bool act(borg::body::pioneer_action a, double v = borg::body::command_merger::none) { return unit->act(a, v); }
    void set_velocity(double v, double w) { unit->set_velocity(v, w); }
    /// Every location has its position (location_at's static_assert).
    [[nodiscard]] static std::optional<vec2> where(robot::location l) {
        return location_at[static_cast<std::size_t>(l)];
    }
    [[nodiscard]] static std::span<const segment> walls() { return apartment_walls; }
};

namespace {

/// Counts per control cycle (BORG_FIRMWARE_MEASURE=1; nothing otherwise): firmware/measure.hpp.
firmware::cycle_meter<BORG_FIRMWARE_MEASURE != 0> meter;

/// The implementations' own code (their update and on_start), counted apart
/// from borg's in the measured build: it runs inside exec.tick.
template <class F>
void user_code(F&& f) {
    meter.time(firmware::part::user, f);
}

}  // namespace

// ------------------------------------------------------------ implementations (examples/fetch_cup's)

/// The implementations' hook (examples/fetch_cup/implementations.hpp): their code, measured as the user's.
template <class F>
void fetch_cup_user_code(F&& f) {
    user_code(f);
}
namespace fetch_cup_ns = robot;
#include "../../examples/fetch_cup/implementations.hpp"

using fetch_cup_impl::wrap;

// ------------------------------------------------------------ the program

namespace {

double origin = 0;  // board time when the program started: every line's t= is from here

/// One line per behavior event.
struct printer {
    void on_event(const borg::trace_event& e);
};

void print_event(const borg::trace_event& e) {
    const double at = e.at - origin > 0 ? e.at - origin : 0.0;
    const auto n = static_cast<int>(e.name.size());
    switch (e.kind) {
        case borg::trace_event::start:
            say("t=%6.1f s  start    %-16.*s %.*s with %.*s%s%.*s\n", at, n, e.name.data(),
                static_cast<int>(e.behavior.size()), e.behavior.data(), static_cast<int>(e.implementation.size()),
                e.implementation.data(), e.detail.empty() ? "" : " : ", static_cast<int>(e.detail.size()),
                e.detail.data());
            break;
        case borg::trace_event::finish: say("t=%6.1f s  finish   %.*s\n", at, n, e.name.data()); break;
        case borg::trace_event::stop:
            say("t=%6.1f s  stop     %-16.*s (%.*s)\n", at, n, e.name.data(), static_cast<int>(e.detail.size()),
                e.detail.data());
            break;
        default: {
            const auto k = borg::to_string(e.kind);
            say("t=%6.1f s  %-8.*s %-16.*s %.*s\n", at, static_cast<int>(k.size()), k.data(), n, e.name.data(),
                static_cast<int>(e.detail.size()), e.detail.data());
            break;
        }
    }
}


void printer::on_event(const borg::trace_event& e) {
    meter.time(firmware::part::trace, [&] { print_event(e); });
}

using executive = borg::executive<robot::fetch_cup, robot_body, printer>;

connection conn{firmware::uart_transport{}, firmware::board_clock{}, {.enable_motors = true}};
controller ctl{conn};
robot_body body{&ctl.pioneer(0)};
executive exec{body, printer{}, 1};

/// Prints the link's status and message when the status changed.
struct link_watch {
    borg::body::link_status last = borg::body::link_status::idle;
    void operator()() {
        const auto st = conn.status();
        if (st == last) return;
        last = st;
        const auto s = borg::body::to_string(st);
        const auto m = conn.message();
        say("t=%6.1f s  link     %.*s: %.*s\n", conn.now() - origin, static_cast<int>(s.size()), s.data(),
            static_cast<int>(m.size()), m.data());
    }
} watch;

/// Perception from SIPs only: the pose is the odometry from the start pose;
/// the cup is held when the paddles are closed with something in the inner beam.
void perceive(executive::memory_type& m, double t) {
    const auto x = m.value(robot::mem::robot_x);
    const auto y = m.value(robot::mem::robot_y);
    const auto th = m.value(robot::mem::robot_th);
    if (!x || !y || !th) return;
    const double c = std::cos(start.th), s = std::sin(start.th);
    const vec2 p{start.x + c * *x - s * *y, start.y + s * *x + c * *y};
    m.write(robot::mem::pose_x, p.x, t);
    m.write(robot::mem::pose_y, p.y, t);
    m.write(robot::mem::pose_th, wrap(start.th + *th), t);
    for (std::size_t i = 0; i != location_at.size(); ++i) {
        if (std::hypot(location_at[i].x - p.x, location_at[i].y - p.y) < 0.2)
            m.write(robot::mem::locations, static_cast<robot::location>(i), t);
    }
    const auto beam = m.value(robot::mem::gripper_beam);
    const auto closed = m.value(robot::mem::gripper_closed);
    m.write(robot::mem::cup_holding, beam.value_or(false) && closed.value_or(false), t);
}

/// Motion commands sent so far (VEL, RVEL, VEL2, MOVE, ROTATE, HEAD, DHEAD, DCHEAD).
std::uint64_t motion_commands() {
    using c = borg::body::arcos::command;
    std::uint64_t n = 0;
    for (const c k : {c::vel, c::rvel, c::vel2, c::move, c::rotate, c::head, c::dhead, c::dchead})
        n += conn.stats().sent_of(k);
    return n;
}

/// Whole milliseconds to wait for `s` seconds (rounded up; 0 for a time
/// past; a second at most: the loop looks again at least that often).
std::uint32_t until_ms(double s) {
    if (!(s > 0)) return 0;
    return s >= 1.0 ? 1000u : static_cast<std::uint32_t>(std::ceil(s * 1000.0));
}

/// Updates the body at every wake-up for `s` seconds (the robot is told what it was last asked).
void settle(double s) {
    const double until = ctl.now() + s;
    while (ctl.now() < until) {
        ctl.update(exec.memory());
        watch();
        board::wait_for_interrupt();
    }
}

void print_stats(double task_seconds) {
    const auto& d = conn.decoder_stats();
    const auto& c = conn.stats();
    const auto serial = board::serial_stats();
    say("link stats: %llu packets, bad checksums %llu, bad lengths %llu, resyncs %llu, unreadable SIPs %llu, "
        "SIP losses %llu, motor stops %llu; serial: %lu bytes in (%lu dropped), %lu out\n",
        static_cast<unsigned long long>(d.packets), static_cast<unsigned long long>(d.bad_checksum),
        static_cast<unsigned long long>(d.bad_length), static_cast<unsigned long long>(d.dropped()),
        static_cast<unsigned long long>(c.bad_sips), static_cast<unsigned long long>(c.sip_losses),
        static_cast<unsigned long long>(c.motor_stops), static_cast<unsigned long>(serial.rx_bytes),
        static_cast<unsigned long>(serial.rx_dropped), static_cast<unsigned long>(serial.tx_bytes));
    const double all = static_cast<double>(board::cycles());
    say("board: %.1f s since boot, the task %.1f s; the core busy %.1f %% of the time (%llu of %llu cycles at %lu Hz)\n",
        board::now(), task_seconds, all > 0 ? 100.0 * (all - static_cast<double>(board::idle_cycles())) / all : 0.0,
        static_cast<unsigned long long>(board::cycles() - board::idle_cycles()),
        static_cast<unsigned long long>(board::cycles()), static_cast<unsigned long>(board::core_clock_hz()));
    meter.report(say);
}

/// When the behaviors are ticked: after each SIP (hz 0; and 0.15 s after the last tick if none
/// came), or every 1/hz s by the board clock. The body is updated in between either way.
struct tick_pacing {
    int hz = 0;
    double last = -1e300;  // the last tick
    double next = -1e300;  // hz > 0: the next one
    bool due(double t, std::size_t sips) {
        if (hz == 0) {
            if (sips == 0 && t - last < 0.15) return false;  // after each SIP, or 0.15 s after the last tick
        } else {
            if (t < next) return false;
            const double period = 1.0 / hz;
            next = next + period > t ? next + period : t + period;  // late by more than a period: no burst
        }
        last = t;
        return true;
    }
    /// The latest time the next tick falls due (without a SIP).
    [[nodiscard]] double next_due() const { return hz == 0 ? last + 0.15 : next; }
} pacing;

/// The command line: --tick-hz N (or --tick-hz=N), N from 0 to 100. False, with one line saying
/// what and where, otherwise.
bool read_command_line() {
    const auto line = board::command_line();
    if (!line) {
        say("robot: the command line could not be read (more than %u characters?): not starting\n",
            static_cast<unsigned>(board::command_line_capacity));
        return false;
    }
    const std::string_view all = *line;
    const auto where = [&](std::string_view w) { return static_cast<int>(w.data() - all.data()) + 1; };
    std::string_view rest = all;
    const auto word = [&rest]() {
        while (!rest.empty() && rest.front() == ' ') rest.remove_prefix(1);
        const std::size_t end = std::min(rest.find(' '), rest.size());
        const std::string_view w{rest.data(), end};  // no substr: its range check is an exception's path
        rest.remove_prefix(end);
        return w;
    };
    for (std::string_view w = word(); !w.empty(); w = word()) {
        std::string_view value;
        if (w == "--tick-hz") {
            value = word();
            if (value.empty()) {
                say("robot: command line '%.*s', column %d: --tick-hz needs a value: 0 (after each SIP) or a rate "
                    "of 1 to 100 Hz\n",
                    static_cast<int>(all.size()), all.data(), where(w));
                return false;
            }
        } else if (w.starts_with("--tick-hz=")) {
            value = {w.data() + 10, w.size() - 10};
        } else {
            say("robot: command line '%.*s', column %d: unknown argument '%.*s' (the firmware takes --tick-hz N: 0 "
                "after each SIP, or 1 to 100 Hz)\n",
                static_cast<int>(all.size()), all.data(), where(w), static_cast<int>(w.size()), w.data());
            return false;
        }
        int n = 0;
        bool number = !value.empty() && value.size() <= 3;
        for (const char c : value) {
            number = number && c >= '0' && c <= '9';
            n = n * 10 + (c - '0');
        }
        if (!number || n > 100) {
            say("robot: command line '%.*s', column %d: --tick-hz %.*s is not 0 (after each SIP) nor a rate of 1 to "
                "100 Hz\n",
                static_cast<int>(all.size()), all.data(), where(value), static_cast<int>(value.size()), value.data());
            return false;
        }
        pacing.hz = n;
    }
    return true;
}

}  // namespace

int main() {
    board::init();
    origin = board::now();
    if (!read_command_line()) return 4;
    char paced[64];
    if (pacing.hz == 0) {
        std::snprintf(paced, sizeof paced, "after each SIP (every 0.15 s without one)");
    } else {
        std::snprintf(paced, sizeof paced, "at %d Hz by the board clock (--tick-hz %d)", pacing.hz, pacing.hz);
    }
    say("robot: fetch_cup on the Pioneer on %.*s; the pose from odometry from the start pose (%.2f, %.2f), the cup "
        "from the gripper's beams; the behaviors ticked %s\n",
        static_cast<int>(board::serial_name().size()), board::serial_name().data(), start.x, start.y, paced);
    const bool connected = meter.time_connect([] { return conn.connect(); });
    watch();
    if (!connected) {
        const auto e = conn.error();
        say("\nFAILED: cannot connect: %.*s\n", static_cast<int>(e.size()), e.data());
        return 2;
    }

    constexpr double limit = 300.0;
    const double begin = ctl.now();
    bool lost = false, timed_out = false;
    exec.start({});
    meter.start();
    // The body is updated when bytes came and the line then stayed quiet
    // for a millisecond (a SIP's bytes come together: the whole packet is
    // decoded in one update, as a UART's idle-line interrupt would have it),
    // or the receive ring is half full, or when the body has work without
    // bytes (ctl.next_due(): the link's timers, the commands of the last
    // SIP); not at the other wake-ups. The behaviors tick as `pacing` says
    // (after each SIP, or 0.15 s after the last tick if none came; or
    // --tick-hz's).
    std::uint32_t due_ms = board::milliseconds();
    std::uint32_t rx_seen = board::serial_stats().rx_bytes, rx_at = due_ms;
    for (;;) {
        board::wait_for_interrupt();
        const std::uint32_t ms = board::milliseconds();
        const std::uint32_t rx = board::serial_stats().rx_bytes;
        if (rx != rx_seen) {
            rx_seen = rx;
            rx_at = ms;
        }
        const bool bytes = board::serial_readable() &&
                           (ms - rx_at >= 2 || board::serial_pending() >= board::serial_capacity / 2);
        if (!bytes && static_cast<std::int32_t>(ms - due_ms) < 0) continue;
        std::size_t sips = 0;
        meter.time_update([&] { return sips = ctl.update(exec.memory()); });
        watch();
        if (conn.status() != borg::body::link_status::connected) {
            exec.stop();  // the robot is gone: stop every behavior (the connection has sent STOP)
            lost = true;
            break;
        }
        const double t = ctl.pioneer(0).updated_at();  // the update's time (no other clock reading)
        if (pacing.due(t, sips)) {
            meter.time(firmware::part::perceive, [&] { perceive(exec.memory(), t); });
            meter.time(firmware::part::tick, [&] { exec.tick(t); });
            if (exec.failed()) {
                exec.stop();
                break;
            }
            if (exec.status() != borg::status::running) break;
            if (t - begin >= limit) {
                say("t=%6.1f s  giving up after %.0f s\n", t - origin, limit);
                exec.stop();
                timed_out = true;
                break;
            }
        }
        due_ms = ms + until_ms(std::min(ctl.next_due(), pacing.next_due()) - t);
    }
    const double task_seconds = ctl.now() - begin;

    if (lost) {
        const auto s = borg::body::to_string(conn.status());
        const auto m = conn.message();
        say("\nFAILED: the link to the robot is %.*s: %.*s\n", static_cast<int>(s.size()), s.data(),
            static_cast<int>(m.size()), m.data());
        const std::uint64_t motion_at_loss = motion_commands();  // the connection's STOP, VEL 0, RVEL 0 included
        print_stats(task_seconds);
        conn.disconnect();  // ENABLE 0 and CLOSE; no motion
        say("t=%6.1f s  exit 3: %llu motion commands sent after the stop\n", board::now() - origin,
            static_cast<unsigned long long>(motion_commands() - motion_at_loss));
        return 3;
    }
    ctl.pioneer(0).stop();
    settle(0.5);
    const auto x = exec.memory().value(robot::mem::pose_x);
    const auto y = exec.memory().value(robot::mem::pose_y);
    const auto held = exec.memory().value(robot::mem::cup_holding);
    const double off = x && y ? std::hypot(*x - kitchen.x, *y - kitchen.y) : 1e9;
    const bool ok = !timed_out && exec.status() == borg::status::finished && off < 0.6;
    say("\n%s after %llu ticks, %.1f s: the robot is at (%.2f, %.2f) (odometry), %.2f m from the kitchen (%.2f, %.2f), "
        "the cup %s\n",
        ok ? "DONE" : "FAILED", static_cast<unsigned long long>(exec.ticks()), task_seconds, x.value_or(0),
        y.value_or(0), off, kitchen.x, kitchen.y, held.value_or(false) ? "in the gripper" : "not in the gripper");
    for (const auto& reason : exec.reasons()) {
        const auto r = std::string_view{reason.text};
        say("  fetch_cup failed: %.*s\n", static_cast<int>(r.size()), r.data());
    }
    print_stats(task_seconds);
    conn.disconnect();
    return ok ? 0 : 1;
}
