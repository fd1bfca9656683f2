// borg/body/pioneer_commands.hpp - what behaviors ask a Pioneer to do,
// merged per channel and sent once per robot cycle.
//
//   borg::body::command_merger m;
//   m.act(MOVEFORWARD, 0.3);  m.act(TURNLEFT, 0.2);  m.act(MOVEFORWARD, 0.1);  // one tick
//   m.emit(now, params, send);   // when the cycle is due: VEL 100, RVEL 11 (the latest per channel)
//   m.act(SETV, 0.4);  m.act(MOVE, 0.5);           // next cycle: SETV 400, MOVE 500, once
//   if (!m.act(DHEAD, 4.0)) puts(m.last_refusal().text().c_str());  // "DHEAD: beyond +-180 degrees ..."
//
// Channels, each holding the latest request:
// - translation: a speed, m/s (MOVEFORWARD, MOVEBACKWARD, set_velocity),
//   sent as VEL mm/s; or a distance, m (MOVE, move_by), sent as MOVE mm;
// - rotation: a rate, rad/s (TURNLEFT, TURNRIGHT, set_velocity), sent as
//   RVEL deg/s; an absolute heading, rad (HEADING, set_heading), sent as
//   HEAD deg; or a turn by an angle, rad (DHEAD, turn_by), sent as DHEAD deg;
// - wheels: left and right wheel speeds, m/s (set_wheels), sent as VEL2. The
//   latest of {translation or rotation, wheels} picks the mode, as ARCOS does;
// - the limits, one channel each: the maximum speed, m/s (SETV), the
//   acceleration and the deceleration, m/s^2 (SETA: > 0 accelerates, < 0
//   decelerates, as ARCOS takes it), the maximum rotation rate, rad/s
//   (SETRV), the rotational acceleration and deceleration, rad/s^2 (SETRA);
// - the grip pressure: the squeeze time after contact, s (GRIP_PRESSURE,
//   sent as GRIPPER 16 and GRIPPERVAL in 20 ms units);
// - paddles and lift: the latest GRIPPER command for each (OPEN, CLOSE,
//   GRIPPER_STOP; LIFT_UP, LIFT_DOWN, LIFT_STOP, LIFT_CARRY: run the lift
//   this long, s, + up, - down, sent as GRIPPER 17 and GRIPPERVAL; STORE,
//   DEPLOY and HALT set both);
// - motors: ENABLE 1 / 0;
// - stop: STOP (the set points become 0); a motion request after it in the
//   same cycle cancels the STOP. e_stop() is not merged: E_STOP goes out at once.
//
// When each goes out:
// - Speeds, rates and headings are set points. One goes out when it was
//   requested and its value (as sent, in whole mm/s, deg/s, deg) differs
//   from what was sent last, and again every `keepalive` s (0.5, ARIA's
//   rate) while nothing changes.
// - MOVE, DHEAD and LIFT_CARRY are one-shot: each request goes out once, at
//   the next cycle, and is never re-sent (a DHEAD 90 re-sent every 0.5 s
//   would spin the robot for ever; a MOVE re-sent would never arrive). The
//   robot then runs on its own: while a MOVE or DHEAD runs, the keep-alive
//   re-sends only the other channel's set point, or PULSE. So ask for a
//   one-shot once (in on_start, or when a condition first holds), not in
//   every update: every call is a new MOVE. Within one cycle the latest
//   request of the channel wins (MOVE 0.5 then VEL 0.2: VEL 200; two DHEADs:
//   the second, not their sum).
// - Limits and the grip pressure go out when they change (in whole mm/s,
//   mm/s^2, deg/s, deg/s^2, 20 ms), never as a keep-alive, and once more at
//   the start of a new session (the robot resets them when it reconnects).
// - A gripper command asked for again goes out again once `keepalive` s
//   have passed since it was sent.
// - With nothing to say for `keepalive` s, a PULSE keeps the robot's
//   watchdog quiet.
// One cycle sends, in this order: STOP, ENABLE, the limits, motion, the
// grip pressure, paddles, lift (so a MOVE asked with MOTORS_ON or SETV in
// the same cycle arrives after them).
//
// A request the robot cannot carry out as asked is refused: act() and the
// typed calls that can refuse return false, the channel keeps what it had,
// and last_refusal() says which action and why (a value that is not a
// number; a MOVE beyond +-32.767 m, what one ARCOS argument carries; a
// DHEAD beyond +-180 degrees, which the robot's heading servo would turn
// the short way; a negative maximum; an acceleration that rounds to 0; a
// lift run or grip pressure beyond what GRIPPERVAL carries). Nothing here
// allocates or throws.
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <limits>
#include <numbers>
#include <string_view>

#include "borg/body/arcos/commands.hpp"
#include "borg/body/arcos/packet.hpp"
#include "borg/body/arcos/robot_params.hpp"
#include "borg/time.hpp"

namespace borg::body {

/// What pioneer.act(action, value) can do.
enum class pioneer_action : std::uint8_t {
    move_forward,   // value: speed, m/s (>= 0; default_speed if none)
    move_backward,  // value: speed, m/s
    turn_left,      // value: rate, rad/s (counter-clockwise; default_turn_rate if none)
    turn_right,     // value: rate, rad/s (clockwise)
    stop,           // translation and rotation 0, STOP
    e_stop,         // E_STOP at once
    heading,        // value: absolute heading, rad, in the odometry frame
    gripper_open,   // paddles open
    gripper_close,  // paddles close
    gripper_stop,   // paddles stop
    lift_up,
    lift_down,
    lift_stop,
    gripper_store,   // close and raise
    gripper_deploy,  // open and lower
    gripper_halt,    // paddles and lift stop
    motors_on,       // ENABLE 1
    motors_off,      // ENABLE 0
    move,                  // value: distance, m (+ forward), once: MOVE mm
    turn_by,               // value: angle, rad (counter-clockwise +, at most pi), once: DHEAD deg
    max_velocity,          // value: m/s (>= 0): SETV mm/s
    acceleration,          // value: m/s^2, > 0 acceleration, < 0 deceleration: SETA mm/s^2
    max_rot_velocity,      // value: rad/s (>= 0): SETRV deg/s
    rot_acceleration,      // value: rad/s^2, > 0 acceleration, < 0 deceleration: SETRA deg/s^2
    grip_pressure,         // value: squeeze time after contact, s (0-5.1): GRIPPER 16, GRIPPERVAL 20 ms units
    lift_carry,            // value: lift run time, s (+ up, - down), once: GRIPPER 17, GRIPPERVAL 20 ms units
};

/// The architecture's names: `pioneer.act(MOVEFORWARD, 0.3)`. In
/// borg::body, or `using namespace borg::body::actions;`.
inline namespace actions {
inline constexpr pioneer_action MOVEFORWARD = pioneer_action::move_forward;
inline constexpr pioneer_action MOVEBACKWARD = pioneer_action::move_backward;
inline constexpr pioneer_action TURNLEFT = pioneer_action::turn_left;
inline constexpr pioneer_action TURNRIGHT = pioneer_action::turn_right;
inline constexpr pioneer_action STOP = pioneer_action::stop;
inline constexpr pioneer_action E_STOP = pioneer_action::e_stop;
inline constexpr pioneer_action HEADING = pioneer_action::heading;
inline constexpr pioneer_action OPEN = pioneer_action::gripper_open;
inline constexpr pioneer_action CLOSE = pioneer_action::gripper_close;
inline constexpr pioneer_action GRIPPER_STOP = pioneer_action::gripper_stop;
inline constexpr pioneer_action LIFT_UP = pioneer_action::lift_up;
inline constexpr pioneer_action LIFT_DOWN = pioneer_action::lift_down;
inline constexpr pioneer_action LIFT_STOP = pioneer_action::lift_stop;
inline constexpr pioneer_action STORE = pioneer_action::gripper_store;
inline constexpr pioneer_action DEPLOY = pioneer_action::gripper_deploy;
inline constexpr pioneer_action HALT = pioneer_action::gripper_halt;
inline constexpr pioneer_action MOTORS_ON = pioneer_action::motors_on;
inline constexpr pioneer_action MOTORS_OFF = pioneer_action::motors_off;
inline constexpr pioneer_action MOVE = pioneer_action::move;
inline constexpr pioneer_action DHEAD = pioneer_action::turn_by;
inline constexpr pioneer_action SETV = pioneer_action::max_velocity;
inline constexpr pioneer_action SETA = pioneer_action::acceleration;
inline constexpr pioneer_action SETRV = pioneer_action::max_rot_velocity;
inline constexpr pioneer_action SETRA = pioneer_action::rot_acceleration;
inline constexpr pioneer_action GRIP_PRESSURE = pioneer_action::grip_pressure;
inline constexpr pioneer_action LIFT_CARRY = pioneer_action::lift_carry;
}  // namespace actions

/// The architecture's name of an action ("MOVEFORWARD", "DHEAD", ...).
[[nodiscard]] constexpr std::string_view to_string(pioneer_action a) noexcept {
    switch (a) {
        case pioneer_action::move_forward: return "MOVEFORWARD";
        case pioneer_action::move_backward: return "MOVEBACKWARD";
        case pioneer_action::turn_left: return "TURNLEFT";
        case pioneer_action::turn_right: return "TURNRIGHT";
        case pioneer_action::stop: return "STOP";
        case pioneer_action::e_stop: return "E_STOP";
        case pioneer_action::heading: return "HEADING";
        case pioneer_action::gripper_open: return "OPEN";
        case pioneer_action::gripper_close: return "CLOSE";
        case pioneer_action::gripper_stop: return "GRIPPER_STOP";
        case pioneer_action::lift_up: return "LIFT_UP";
        case pioneer_action::lift_down: return "LIFT_DOWN";
        case pioneer_action::lift_stop: return "LIFT_STOP";
        case pioneer_action::gripper_store: return "STORE";
        case pioneer_action::gripper_deploy: return "DEPLOY";
        case pioneer_action::gripper_halt: return "HALT";
        case pioneer_action::motors_on: return "MOTORS_ON";
        case pioneer_action::motors_off: return "MOTORS_OFF";
        case pioneer_action::move: return "MOVE";
        case pioneer_action::turn_by: return "DHEAD";
        case pioneer_action::max_velocity: return "SETV";
        case pioneer_action::acceleration: return "SETA";
        case pioneer_action::max_rot_velocity: return "SETRV";
        case pioneer_action::rot_acceleration: return "SETRA";
        case pioneer_action::grip_pressure: return "GRIP_PRESSURE";
        case pioneer_action::lift_carry: return "LIFT_CARRY";
    }
    return "?";
}

/// Gripper requests for pioneer.gripper(...).
enum class gripper_request : std::uint8_t { open, close, stop, lift_up, lift_down, lift_stop, store, deploy, halt };

[[nodiscard]] constexpr arcos::gripper_command to_command(gripper_request g) noexcept {
    using arcos::gripper_command;
    switch (g) {
        case gripper_request::open: return gripper_command::open;
        case gripper_request::close: return gripper_command::close;
        case gripper_request::stop: return gripper_command::stop;
        case gripper_request::lift_up: return gripper_command::lift_up;
        case gripper_request::lift_down: return gripper_command::lift_down;
        case gripper_request::lift_stop: return gripper_command::lift_stop;
        case gripper_request::store: return gripper_command::store;
        case gripper_request::deploy: return gripper_command::deploy;
        case gripper_request::halt: return gripper_command::halt;
    }
    return gripper_command::halt;
}

/// Why the last request was refused: the action, and what was wrong with
/// its value. text() is "<action>: <reason>"; both are empty when nothing
/// was refused.
struct request_refusal {
    std::string_view action{};
    std::string_view reason{};

    [[nodiscard]] constexpr bool empty() const noexcept { return reason.empty(); }
    /// "DHEAD: beyond +-180 degrees ...", in a buffer of its own (no allocation).
    struct message {
        std::array<char, 160> chars{};
        std::size_t size = 0;
        [[nodiscard]] constexpr std::string_view view() const noexcept { return {chars.data(), size}; }
        [[nodiscard]] constexpr const char* c_str() const noexcept { return chars.data(); }
    };
    [[nodiscard]] constexpr message text() const noexcept {
        message m;
        const auto put = [&m](std::string_view s) {
            for (const char c : s) {
                if (m.size + 1 < m.chars.size()) m.chars[m.size++] = c;
            }
        };
        if (empty()) return m;
        put(action);
        put(": ");
        put(reason);
        m.chars[m.size] = '\0';
        return m;
    }
};

struct command_options {
    seconds cycle = 0.1;              // the robot cycle: merged commands go out this often
    seconds keepalive = 0.5;          // set points re-sent (or PULSE) at least this often
    double default_speed = 0.3;       // m/s, MOVEFORWARD / MOVEBACKWARD without a value
    double default_turn_rate = 0.5;   // rad/s, TURNLEFT / TURNRIGHT without a value
};

/// The requests of one cycle, merged, and what was sent.
class command_merger {
public:
    static constexpr double none = std::numeric_limits<double>::quiet_NaN();

    enum class motion_mode : std::uint8_t { none, velocity, wheels };
    enum class translation_kind : std::uint8_t { speed, distance };
    enum class rotation_kind : std::uint8_t { rate, heading, turn };

    constexpr explicit command_merger(const command_options& o = {}) noexcept : opt_(o) {}

    // ------------------------------------------------------------ requests

    /// The architecture's pioneer.do(action, value). False (and
    /// last_refusal() says why) for a value that is not a number (NaN
    /// means "the default" where one exists), or one the action cannot
    /// carry out as asked.
    bool act(pioneer_action a, double value = none) noexcept {
        const bool given = !std::isnan(value);
        if (given && !std::isfinite(value)) return refuse(a, "the value is infinite");
        const auto needs = [&](std::string_view what) { return given || refuse(a, what); };
        switch (a) {
            case pioneer_action::move_forward: set_translation(std::fabs(given ? value : opt_.default_speed)); return true;
            case pioneer_action::move_backward: set_translation(-std::fabs(given ? value : opt_.default_speed)); return true;
            case pioneer_action::turn_left: set_rotation(std::fabs(given ? value : opt_.default_turn_rate)); return true;
            case pioneer_action::turn_right: set_rotation(-std::fabs(given ? value : opt_.default_turn_rate)); return true;
            case pioneer_action::stop: stop(); return true;
            case pioneer_action::e_stop: e_stop_requested_ = true; zero_set_points(); return true;
            case pioneer_action::heading:
                if (!needs("no heading given (rad)")) return false;
                set_heading(value);
                return true;
            case pioneer_action::gripper_open: gripper(gripper_request::open); return true;
            case pioneer_action::gripper_close: gripper(gripper_request::close); return true;
            case pioneer_action::gripper_stop: gripper(gripper_request::stop); return true;
            case pioneer_action::lift_up: gripper(gripper_request::lift_up); return true;
            case pioneer_action::lift_down: gripper(gripper_request::lift_down); return true;
            case pioneer_action::lift_stop: gripper(gripper_request::lift_stop); return true;
            case pioneer_action::gripper_store: gripper(gripper_request::store); return true;
            case pioneer_action::gripper_deploy: gripper(gripper_request::deploy); return true;
            case pioneer_action::gripper_halt: gripper(gripper_request::halt); return true;
            case pioneer_action::motors_on: enable_motors(true); return true;
            case pioneer_action::motors_off: enable_motors(false); return true;
            case pioneer_action::move: return needs("no distance given (m)") && move_by(value);
            case pioneer_action::turn_by: return needs("no angle given (rad)") && turn_by(value);
            case pioneer_action::max_velocity: return needs("no speed given (m/s)") && set_max_velocity(value);
            case pioneer_action::max_rot_velocity:
                return needs("no rate given (rad/s)") && set_max_rot_velocity(value);
            case pioneer_action::acceleration:
                if (!needs("no acceleration given (m/s^2; > 0 accelerates, < 0 decelerates)")) return false;
                return value < 0 ? set_deceleration(-value) : set_acceleration(value);
            case pioneer_action::rot_acceleration:
                if (!needs("no acceleration given (rad/s^2; > 0 accelerates, < 0 decelerates)")) return false;
                return value < 0 ? set_rot_deceleration(-value) : set_rot_acceleration(value);
            case pioneer_action::grip_pressure: return needs("no time given (s)") && set_grip_pressure(value);
            case pioneer_action::lift_carry: return needs("no time given (s, + up, - down)") && lift_carry(value);
        }
        return refuse(a, "not an action");
    }

    /// Translation, m/s.
    void set_translation(double v) noexcept {
        if (!std::isfinite(v)) return (void)refuse("set_translation", "the speed is not a number");
        enter_velocity_mode();
        trans_kind_ = translation_kind::speed;
        trans_ = v;
        move_pending_ = false;
        stop_requested_ = false;
    }
    /// Rotation rate, rad/s, counter-clockwise positive.
    void set_rotation(double w) noexcept {
        if (!std::isfinite(w)) return (void)refuse("set_rotation", "the rate is not a number");
        enter_velocity_mode();
        rot_kind_ = rotation_kind::rate;
        rot_ = w;
        turn_pending_ = false;
        stop_requested_ = false;
    }
    /// Translation (m/s) and rotation rate (rad/s) together.
    void set_velocity(double v, double w) noexcept {
        set_translation(v);
        set_rotation(w);
    }
    /// Absolute heading, rad, in the odometry frame.
    void set_heading(double th) noexcept {
        if (!std::isfinite(th)) return (void)refuse("set_heading", "the heading is not a number");
        enter_velocity_mode();
        rot_kind_ = rotation_kind::heading;
        heading_ = th;
        turn_pending_ = false;
        stop_requested_ = false;
    }
    /// MOVE: drive `d` m (+ forward) along the heading and stop; once.
    /// The robot drives at most at its maximum speed (SETV).
    bool move_by(double d) noexcept {
        if (!std::isfinite(d)) return refuse(pioneer_action::move, "the distance is not a number");
        if (!fits(mm(d))) return refuse(pioneer_action::move, "beyond +-32.767 m, what one ARCOS MOVE carries (mm in 16 bits)");
        enter_velocity_mode();
        trans_kind_ = translation_kind::distance;
        move_ = d;
        move_pending_ = true;
        stop_requested_ = false;
        return true;
    }
    /// DHEAD: turn by `dth` rad (counter-clockwise +) from the heading the
    /// robot has when it arrives; once. At most pi either way: the robot's
    /// heading servo turns the short way to its target.
    bool turn_by(double dth) noexcept {
        if (!std::isfinite(dth)) return refuse(pioneer_action::turn_by, "the angle is not a number");
        if (std::llabs(deg(dth)) > 180)
            return refuse(pioneer_action::turn_by,
                          "beyond +-180 degrees the robot's heading servo turns the short way; split the turn");
        enter_velocity_mode();
        rot_kind_ = rotation_kind::turn;
        turn_ = dth;
        turn_pending_ = true;
        stop_requested_ = false;
        return true;
    }
    /// Wheel speeds, m/s (VEL2).
    void set_wheels(double left, double right) noexcept {
        if (!std::isfinite(left) || !std::isfinite(right))
            return (void)refuse("set_wheels", "a wheel speed is not a number");
        mode_ = motion_mode::wheels;
        left_ = left;
        right_ = right;
        move_pending_ = false;
        turn_pending_ = false;
        stop_requested_ = false;
    }
    /// STOP: the set points become 0 and STOP goes out with the next cycle.
    void stop() noexcept {
        zero_set_points();
        stop_requested_ = true;
    }
    /// E_STOP goes out with the next emit, whatever the cycle.
    void e_stop() noexcept {
        zero_set_points();
        e_stop_requested_ = true;
    }

    /// SETV: the maximum translational speed, m/s (>= 0); VEL and MOVE keep under it.
    bool set_max_velocity(double v) noexcept {
        return set_limit(max_vel_, pioneer_action::max_velocity, v, 1000.0, "a maximum speed is not negative");
    }
    /// SETA with a positive value: the translational acceleration, m/s^2 (> 0).
    bool set_acceleration(double a) noexcept {
        return set_rate(accel_, pioneer_action::acceleration, a, 1000.0, "rounds to 0 mm/s^2, which the robot ignores");
    }
    /// SETA with a negative value: the translational deceleration, m/s^2 (> 0).
    bool set_deceleration(double a) noexcept {
        return set_rate(decel_, pioneer_action::acceleration, a, 1000.0, "rounds to 0 mm/s^2, which the robot ignores");
    }
    /// SETRV: the maximum rotation rate, rad/s (>= 0); RVEL, HEAD and DHEAD keep under it.
    bool set_max_rot_velocity(double w) noexcept {
        return set_limit(max_rot_, pioneer_action::max_rot_velocity, w, rad_to_deg, "a maximum rate is not negative");
    }
    /// SETRA with a positive value: the rotational acceleration, rad/s^2 (> 0).
    bool set_rot_acceleration(double a) noexcept {
        return set_rate(rot_accel_, pioneer_action::rot_acceleration, a, rad_to_deg,
                        "rounds to 0 deg/s^2, which the robot ignores");
    }
    /// SETRA with a negative value: the rotational deceleration, rad/s^2 (> 0).
    bool set_rot_deceleration(double a) noexcept {
        return set_rate(rot_decel_, pioneer_action::rot_acceleration, a, rad_to_deg,
                        "rounds to 0 deg/s^2, which the robot ignores");
    }
    /// GRIPPER 16 + GRIPPERVAL: how long the paddles keep squeezing after
    /// contact, s, in 20 ms units (0-5.1 s: the gripper reports it in a byte).
    bool set_grip_pressure(seconds t) noexcept {
        constexpr pioneer_action a = pioneer_action::grip_pressure;
        if (!std::isfinite(t)) return refuse(a, "the time is not a number");
        const std::int64_t units = std::llround(t / 0.02);
        if (units < 0) return refuse(a, "a squeeze time is not negative");
        if (units > 255) return refuse(a, "beyond 5.1 s (255 x 20 ms, what the gripper keeps)");
        grip_pressure_.request(units);
        return true;
    }
    /// GRIPPER 17 + GRIPPERVAL: run the lift for `t` s (+ up, - down), in
    /// 20 ms units; once. It stops at the top or the bottom anyway.
    bool lift_carry(seconds t) noexcept {
        constexpr pioneer_action a = pioneer_action::lift_carry;
        if (!std::isfinite(t)) return refuse(a, "the time is not a number");
        const std::int64_t units = std::llround(t / 0.02);
        if (units == 0) return refuse(a, "rounds to 0 x 20 ms, which the gripper ignores");
        if (!fits(units)) return refuse(a, "beyond +-655 s (20 ms units in 16 bits)");
        lift_.request(arcos::gripper_command::lift_carry, static_cast<std::int16_t>(units));
        return true;
    }

    /// The paddles and the lift are two channels; STORE, DEPLOY and HALT set both.
    void gripper(gripper_request g) noexcept {
        using gc = arcos::gripper_command;
        switch (g) {
            case gripper_request::open:
            case gripper_request::close:
            case gripper_request::stop: paddles_.request(to_command(g)); return;
            case gripper_request::lift_up:
            case gripper_request::lift_down:
            case gripper_request::lift_stop: lift_.request(to_command(g)); return;
            case gripper_request::store:
                paddles_.request(gc::close);
                lift_.request(gc::lift_up);
                return;
            case gripper_request::deploy:
                paddles_.request(gc::open);
                lift_.request(gc::lift_down);
                return;
            case gripper_request::halt:
                paddles_.request(gc::stop);
                lift_.request(gc::lift_stop);
                return;
        }
    }
    void enable_motors(bool on) noexcept {
        motors_ = on;
        motors_requested_ = true;
    }

    /// The last request refused (by act() or a typed call: those that
    /// return bool return false; set_velocity and the other void ones
    /// ignore a value that is not a number), and why; empty if none was.
    [[nodiscard]] const request_refusal& last_refusal() const noexcept { return refusal_; }

    /// The set points are 0 and were sent as 0 (the connection stopped the
    /// robot itself, e.g. when the SIPs stopped).
    void robot_was_stopped(seconds now) noexcept {
        zero_set_points();
        stop_requested_ = false;
        sent_vel_ = 0;
        sent_rot_ = 0;
        sent_trans_kind_ = translation_kind::speed;
        sent_rot_kind_ = rotation_kind::rate;
        sent_mode_ = motion_mode::velocity;
        motion_dirty_ = false;
        last_motion_sent_ = now;
        last_sent_ = now;
    }

    /// Forget what was sent (a new session): every set point and limit
    /// requested goes out again; one-shots already sent do not.
    void new_session() noexcept {
        sent_mode_ = motion_mode::none;
        paddles_.forget();
        lift_.forget();
        for (setting* s : settings()) s->forget();
        grip_pressure_.forget();
        last_sent_ = never;
        last_motion_sent_ = never;
        next_cycle_ = never;
        if (mode_ != motion_mode::none) motion_dirty_ = true;
    }

    // ------------------------------------------------------------ sending

    /// Whether a cycle is due at `now` (or an E_STOP waits).
    [[nodiscard]] bool due(seconds now) const noexcept { return e_stop_requested_ || now >= next_cycle_; }

    /// Sends the merged requests if a cycle is due: calls send(packet) for
    /// each command, in the order STOP, motors, limits, motion, grip
    /// pressure, paddles, lift (E_STOP at once, first). Returns the number
    /// of packets. With `paced` the caller paces the cycle (a SIP came):
    /// the cycle is due half a cycle early, and the next counts from now.
    template <class Send>
    int emit(seconds now, const arcos::robot_params& params, Send&& send, bool paced = false) {
        int n = 0;
        const auto out = [&](const arcos::packet& p) {
            send(p);
            ++n;
        };
        if (e_stop_requested_) {
            out(arcos::cmd::e_stop());
            e_stop_requested_ = false;
            sent_vel_ = 0;
            sent_rot_ = 0;
            sent_trans_kind_ = translation_kind::speed;
            sent_rot_kind_ = rotation_kind::rate;
            sent_mode_ = motion_mode::velocity;
            last_motion_sent_ = now;
            last_sent_ = now;
        }
        if (paced ? now < next_cycle_ - opt_.cycle / 2 : now < next_cycle_) return n;
        next_cycle_ = (paced || next_cycle_ == never || now - next_cycle_ > opt_.cycle) ? now + opt_.cycle
                                                                                       : next_cycle_ + opt_.cycle;

        if (stop_requested_) {
            out(arcos::cmd::stop());
            stop_requested_ = false;
        }
        if (motors_requested_) {
            out(arcos::cmd::enable(motors_));
            motors_requested_ = false;
        }
        emit_setting(max_vel_, arcos::command::setv, 1, out);
        emit_setting(accel_, arcos::command::seta, 1, out);
        emit_setting(decel_, arcos::command::seta, -1, out);
        emit_setting(max_rot_, arcos::command::setrv, 1, out);
        emit_setting(rot_accel_, arcos::command::setra, 1, out);
        emit_setting(rot_decel_, arcos::command::setra, -1, out);

        const bool keepalive = now - last_motion_sent_ >= opt_.keepalive - 1e-9;
        if (mode_ == motion_mode::velocity) {
            const bool switched = sent_mode_ != motion_mode::velocity;
            bool any = false;
            if (trans_kind_ == translation_kind::speed) {
                const std::int64_t vel = mm(clamp(trans_, params.max_velocity_si()));
                if (switched || keepalive || sent_trans_kind_ != translation_kind::speed ||
                    (motion_dirty_ && vel != sent_vel_)) {
                    out(arcos::cmd::vel(vel));
                    sent_vel_ = vel;
                    sent_trans_kind_ = translation_kind::speed;
                    any = true;
                }
            } else if (move_pending_) {
                out(arcos::cmd::move(mm(move_)));
                move_pending_ = false;
                sent_trans_kind_ = translation_kind::distance;
                any = true;
            }
            if (rot_kind_ == rotation_kind::rate) {
                const std::int64_t rot = deg(clamp(rot_, params.max_rot_velocity_si()));
                if (switched || keepalive || sent_rot_kind_ != rotation_kind::rate || (motion_dirty_ && rot != sent_rot_)) {
                    out(arcos::cmd::rvel(rot));
                    sent_rot_ = rot;
                    sent_rot_kind_ = rotation_kind::rate;
                    any = true;
                }
            } else if (rot_kind_ == rotation_kind::heading) {
                const std::int64_t head = heading_deg(heading_);
                if (switched || keepalive || sent_rot_kind_ != rotation_kind::heading ||
                    (motion_dirty_ && head != sent_rot_)) {
                    out(arcos::cmd::head(head));
                    sent_rot_ = head;
                    sent_rot_kind_ = rotation_kind::heading;
                    any = true;
                }
            } else if (turn_pending_) {
                out(arcos::cmd::dhead(deg(turn_)));
                turn_pending_ = false;
                sent_rot_kind_ = rotation_kind::turn;
                any = true;
            }
            sent_mode_ = motion_mode::velocity;
            if (any) last_motion_sent_ = now;
        } else if (mode_ == motion_mode::wheels) {
            const std::int16_t arg = arcos::vel2_arg(left_ * 1000.0, right_ * 1000.0, params.vel2_divisor);
            if (sent_mode_ != motion_mode::wheels || keepalive || (motion_dirty_ && arg != sent_vel2_)) {
                out(arcos::command_packet(arcos::command::vel2, arg));
                sent_vel2_ = arg;
                sent_mode_ = motion_mode::wheels;
                last_motion_sent_ = now;
            }
        }
        motion_dirty_ = false;

        if (grip_pressure_.due()) {
            out(arcos::cmd::gripper(arcos::gripper_command::pressure));
            out(arcos::cmd::gripperval(grip_pressure_.want));
            grip_pressure_.mark_sent();
        }
        paddles_.emit(now, opt_.keepalive, out);
        lift_.emit(now, opt_.keepalive, out);
        if (n != 0) {
            last_sent_ = now;
        } else if (now - last_sent_ >= opt_.keepalive - 1e-9) {
            out(arcos::cmd::pulse());
            last_sent_ = now;
        }
        return n;
    }

    // ------------------------------------------------------------ state

    [[nodiscard]] motion_mode mode() const noexcept { return mode_; }
    [[nodiscard]] double translation() const noexcept { return trans_; }
    [[nodiscard]] translation_kind translation_is() const noexcept { return trans_kind_; }
    [[nodiscard]] double rotation() const noexcept { return rot_; }
    [[nodiscard]] rotation_kind rotation_is() const noexcept { return rot_kind_; }
    [[nodiscard]] double heading() const noexcept { return heading_; }
    /// The last MOVE (m) and DHEAD (rad) asked, and whether they still wait for a cycle.
    [[nodiscard]] double move_distance() const noexcept { return move_; }
    [[nodiscard]] bool move_pending() const noexcept { return move_pending_; }
    [[nodiscard]] double turn_angle() const noexcept { return turn_; }
    [[nodiscard]] bool turn_pending() const noexcept { return turn_pending_; }
    [[nodiscard]] const command_options& options() const noexcept { return opt_; }
    void set_cycle(seconds cycle) noexcept {
        if (cycle > 0.001 && cycle < 10) opt_.cycle = cycle;
    }

private:
    static constexpr double rad_to_deg = 180.0 / std::numbers::pi;

    static double clamp(double v, double limit) noexcept {
        if (!(limit > 0)) return v;
        return v > limit ? limit : (v < -limit ? -limit : v);
    }
    static std::int64_t mm(double v) noexcept { return std::llround(v * 1000.0); }
    static std::int64_t deg(double w) noexcept { return std::llround(w * rad_to_deg); }
    /// Whether an integer argument fits ARCOS's signed 16 bits (as sent: 0x3B or 0x1B and 2 bytes).
    static constexpr bool fits(std::int64_t v) noexcept { return v >= -32767 && v <= 32767; }
    /// HEAD takes 0-359 degrees.
    static std::int64_t heading_deg(double th) noexcept {
        std::int64_t d = std::llround(th * rad_to_deg) % 360;
        if (d < 0) d += 360;
        return d;
    }

    bool refuse(pioneer_action a, std::string_view why) noexcept { return refuse(to_string(a), why); }
    bool refuse(std::string_view what, std::string_view why) noexcept {
        refusal_ = {what, why};
        return false;
    }

    void enter_velocity_mode() noexcept {
        if (mode_ != motion_mode::velocity) {
            mode_ = motion_mode::velocity;
            trans_ = 0;
            rot_ = 0;
            trans_kind_ = translation_kind::speed;
            rot_kind_ = rotation_kind::rate;
            move_pending_ = false;
            turn_pending_ = false;
        }
        motion_dirty_ = true;
    }
    void zero_set_points() noexcept {
        mode_ = motion_mode::velocity;
        trans_ = 0;
        rot_ = 0;
        trans_kind_ = translation_kind::speed;
        rot_kind_ = rotation_kind::rate;
        move_pending_ = false;
        turn_pending_ = false;
        motion_dirty_ = true;
    }

    /// A limit or the grip pressure: the latest request (in whole units, as
    /// sent) and what was sent in this session.
    struct setting {
        std::int32_t want = 0;  // within +-32767: set_limit, set_rate and set_grip_pressure refuse more
        std::int32_t sent = 0;
        bool wanted = false;
        bool sent_valid = false;

        void request(std::int64_t v) noexcept {
            want = static_cast<std::int32_t>(v);
            wanted = true;
        }
        void forget() noexcept { sent_valid = false; }
        [[nodiscard]] bool due() const noexcept { return wanted && (!sent_valid || sent != want); }
        void mark_sent() noexcept {
            sent = want;
            sent_valid = true;
        }
    };
    [[nodiscard]] std::array<setting*, 6> settings() noexcept {
        return {&max_vel_, &accel_, &decel_, &max_rot_, &rot_accel_, &rot_decel_};
    }
    bool set_limit(setting& s, pioneer_action a, double v, double scale, std::string_view negative) noexcept {
        if (!std::isfinite(v)) return refuse(a, "the value is not a number");
        if (v < 0) return refuse(a, negative);
        const std::int64_t units = std::llround(v * scale);
        if (!fits(units)) return refuse(a, "beyond what one ARCOS argument carries (32767 mm/s or deg/s)");
        s.request(units);
        return true;
    }
    bool set_rate(setting& s, pioneer_action a, double v, double scale, std::string_view zero) noexcept {
        if (!std::isfinite(v)) return refuse(a, "the value is not a number");
        if (v < 0) return refuse(a, "an acceleration or deceleration is a magnitude (> 0)");
        const std::int64_t units = std::llround(v * scale);
        if (units == 0) return refuse(a, zero);
        if (!fits(units)) return refuse(a, "beyond what one ARCOS argument carries (32767 mm/s^2 or deg/s^2)");
        s.request(units);
        return true;
    }
    template <class Out>
    static void emit_setting(setting& s, arcos::command c, int sign, Out& out) {
        if (!s.due()) return;
        out(arcos::command_packet(c, sign * s.want));
        s.mark_sent();
    }

    command_options opt_;
    request_refusal refusal_{};
    // requested (the doubles first, then the bytes: no padding between them)
    double trans_ = 0;
    double move_ = 0;
    double rot_ = 0;
    double heading_ = 0;
    double turn_ = 0;
    double left_ = 0;
    double right_ = 0;
    motion_mode mode_ = motion_mode::none;
    translation_kind trans_kind_ = translation_kind::speed;
    rotation_kind rot_kind_ = rotation_kind::rate;
    bool move_pending_ = false;
    bool turn_pending_ = false;
    bool motion_dirty_ = false;
    bool stop_requested_ = false;
    bool e_stop_requested_ = false;
    setting max_vel_{};
    setting accel_{};
    setting decel_{};
    setting max_rot_{};
    setting rot_accel_{};
    setting rot_decel_{};
    setting grip_pressure_{};
    /// One gripper channel: the latest request, and what was sent when. A
    /// request with a value (LIFT_CARRY) is followed by GRIPPERVAL and is
    /// one-shot: each request goes out.
    struct gripper_channel {
        arcos::gripper_command requested = arcos::gripper_command::halt;
        std::int16_t value = 0;
        bool with_value = false;
        bool pending = false;
        arcos::gripper_command sent = arcos::gripper_command::halt;
        bool sent_valid = false;
        seconds sent_at = never;

        void request(arcos::gripper_command c) noexcept {
            requested = c;
            with_value = false;
            pending = true;
        }
        void request(arcos::gripper_command c, std::int16_t v) noexcept {
            requested = c;
            value = v;
            with_value = true;
            pending = true;
        }
        void forget() noexcept { sent_valid = false; }
        template <class Out>
        void emit(seconds now, seconds again_after, Out& out) {
            if (!pending) return;
            pending = false;
            if (!with_value && sent_valid && sent == requested && now - sent_at < again_after - 1e-9) return;
            out(arcos::cmd::gripper(requested));
            if (with_value) out(arcos::cmd::gripperval(value));
            sent = requested;
            sent_valid = true;
            sent_at = now;
        }
    };
    gripper_channel paddles_{};
    gripper_channel lift_{};
    // sent
    std::int64_t sent_vel_ = 0;
    std::int64_t sent_rot_ = 0;
    seconds last_motion_sent_ = never;
    seconds last_sent_ = never;
    seconds next_cycle_ = never;
    std::int16_t sent_vel2_ = 0;
    motion_mode sent_mode_ = motion_mode::none;
    translation_kind sent_trans_kind_ = translation_kind::speed;
    rotation_kind sent_rot_kind_ = rotation_kind::rate;
    bool motors_ = false;
    bool motors_requested_ = false;
};

}  // namespace borg::body
