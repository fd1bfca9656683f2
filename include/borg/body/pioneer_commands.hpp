// borg/body/pioneer_commands.hpp - what behaviors ask a Pioneer to do,
// merged per channel and sent once per robot cycle.
//
//   borg::body::command_merger m;
//   m.act(MOVEFORWARD, 0.3);  m.act(TURNLEFT, 0.2);  m.act(MOVEFORWARD, 0.1);  // one tick
//   m.emit(now, params, send);   // when the cycle is due: VEL 100, RVEL 11 (the latest per channel)
//
// Channels, each holding the latest request:
// - translation: m/s (MOVEFORWARD, MOVEBACKWARD, set_velocity), sent as VEL mm/s;
// - rotation: either a rate, rad/s (TURNLEFT, TURNRIGHT, set_velocity), sent
//   as RVEL deg/s, or an absolute heading, rad (HEADING, set_heading), sent as HEAD deg;
// - wheels: left and right wheel speeds, m/s (set_wheels), sent as VEL2. The
//   latest of {translation or rotation, wheels} picks the mode, as ARCOS does;
// - paddles and lift: the latest GRIPPER command for each (OPEN, CLOSE,
//   GRIPPER_STOP; LIFT_UP, LIFT_DOWN, LIFT_STOP; STORE, DEPLOY and HALT set both);
// - motors: ENABLE 1 / 0;
// - stop: STOP (the set points become 0); a motion request after it in the
//   same cycle cancels the STOP. e_stop() is not merged: E_STOP goes out at once.
// A channel goes out when it was requested and its value (as sent, in whole
// mm/s, deg/s, deg) differs from what was sent last; the motion set points
// are re-sent anyway every `keepalive` s (0.5, ARIA's rate) and, with no set
// point yet, a PULSE keeps the robot's watchdog quiet. A gripper command
// asked for again goes out again once `keepalive` s have passed since it was sent.
#pragma once

#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>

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
}  // namespace actions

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
    enum class rotation_kind : std::uint8_t { rate, heading };

    explicit command_merger(const command_options& o = {}) noexcept : opt_(o) {}

    // ------------------------------------------------------------ requests

    /// The architecture's pioneer.do(action, value). False for a value
    /// that is not a number (NaN means "the default" where one exists).
    bool act(pioneer_action a, double value = none) noexcept {
        const bool given = !std::isnan(value);
        if (given && !std::isfinite(value)) return false;
        switch (a) {
            case pioneer_action::move_forward: set_translation(std::fabs(given ? value : opt_.default_speed)); return true;
            case pioneer_action::move_backward: set_translation(-std::fabs(given ? value : opt_.default_speed)); return true;
            case pioneer_action::turn_left: set_rotation(std::fabs(given ? value : opt_.default_turn_rate)); return true;
            case pioneer_action::turn_right: set_rotation(-std::fabs(given ? value : opt_.default_turn_rate)); return true;
            case pioneer_action::stop: stop(); return true;
            case pioneer_action::e_stop: e_stop_requested_ = true; zero_set_points(); return true;
            case pioneer_action::heading:
                if (!given) return false;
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
        }
        return false;
    }

    /// Translation, m/s.
    void set_translation(double v) noexcept {
        if (!std::isfinite(v)) return;
        enter_velocity_mode();
        trans_ = v;
        stop_requested_ = false;
    }
    /// Rotation rate, rad/s, counter-clockwise positive.
    void set_rotation(double w) noexcept {
        if (!std::isfinite(w)) return;
        enter_velocity_mode();
        rot_kind_ = rotation_kind::rate;
        rot_ = w;
        stop_requested_ = false;
    }
    /// Translation (m/s) and rotation rate (rad/s) together.
    void set_velocity(double v, double w) noexcept {
        set_translation(v);
        set_rotation(w);
    }
    /// Absolute heading, rad, in the odometry frame.
    void set_heading(double th) noexcept {
        if (!std::isfinite(th)) return;
        enter_velocity_mode();
        rot_kind_ = rotation_kind::heading;
        heading_ = th;
        stop_requested_ = false;
    }
    /// Wheel speeds, m/s (VEL2).
    void set_wheels(double left, double right) noexcept {
        if (!std::isfinite(left) || !std::isfinite(right)) return;
        mode_ = motion_mode::wheels;
        left_ = left;
        right_ = right;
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

    /// The set points are 0 and were sent as 0 (the connection stopped the
    /// robot itself, e.g. when the SIPs stopped).
    void robot_was_stopped(seconds now) noexcept {
        zero_set_points();
        stop_requested_ = false;
        sent_vel_ = 0;
        sent_rot_ = 0;
        sent_rot_kind_ = rotation_kind::rate;
        sent_mode_ = motion_mode::velocity;
        motion_dirty_ = false;
        last_motion_sent_ = now;
        last_sent_ = now;
    }

    /// Forget what was sent (a new session): everything requested goes out again.
    void new_session() noexcept {
        sent_mode_ = motion_mode::none;
        paddles_.forget();
        lift_.forget();
        last_sent_ = never;
        last_motion_sent_ = never;
        next_cycle_ = never;
        if (mode_ != motion_mode::none) motion_dirty_ = true;
    }

    // ------------------------------------------------------------ sending

    /// Whether a cycle is due at `now` (or an E_STOP waits).
    [[nodiscard]] bool due(seconds now) const noexcept { return e_stop_requested_ || now >= next_cycle_; }

    /// Sends the merged requests if a cycle is due: calls send(packet) for
    /// each command, in the order STOP, motion, gripper, motors (E_STOP at
    /// once, first). Returns the number of packets.
    template <class Send>
    int emit(seconds now, const arcos::robot_params& params, Send&& send) {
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
            sent_rot_kind_ = rotation_kind::rate;
            sent_mode_ = motion_mode::velocity;
            last_motion_sent_ = now;
            last_sent_ = now;
        }
        if (now < next_cycle_) return n;
        next_cycle_ = (next_cycle_ == never || now - next_cycle_ > opt_.cycle) ? now + opt_.cycle : next_cycle_ + opt_.cycle;

        if (stop_requested_) {
            out(arcos::cmd::stop());
            stop_requested_ = false;
        }
        const bool keepalive = now - last_motion_sent_ >= opt_.keepalive - 1e-9;
        if (mode_ == motion_mode::velocity) {
            const std::int64_t vel = mm(clamp(trans_, params.max_velocity_si()));
            const bool switched = sent_mode_ != motion_mode::velocity;
            bool any = false;
            if (switched || keepalive || (motion_dirty_ && vel != sent_vel_)) {
                out(arcos::cmd::vel(vel));
                sent_vel_ = vel;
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
            } else {
                const std::int64_t head = heading_deg(heading_);
                if (switched || keepalive || sent_rot_kind_ != rotation_kind::heading ||
                    (motion_dirty_ && head != sent_rot_)) {
                    out(arcos::cmd::head(head));
                    sent_rot_ = head;
                    sent_rot_kind_ = rotation_kind::heading;
                    any = true;
                }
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

        paddles_.emit(now, opt_.keepalive, out);
        lift_.emit(now, opt_.keepalive, out);
        if (motors_requested_) {
            out(arcos::cmd::enable(motors_));
            motors_requested_ = false;
        }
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
    [[nodiscard]] double rotation() const noexcept { return rot_; }
    [[nodiscard]] rotation_kind rotation_is() const noexcept { return rot_kind_; }
    [[nodiscard]] double heading() const noexcept { return heading_; }
    [[nodiscard]] const command_options& options() const noexcept { return opt_; }
    void set_cycle(seconds cycle) noexcept {
        if (cycle > 0.001 && cycle < 10) opt_.cycle = cycle;
    }

private:
    static double clamp(double v, double limit) noexcept {
        if (!(limit > 0)) return v;
        return v > limit ? limit : (v < -limit ? -limit : v);
    }
    static std::int64_t mm(double v) noexcept { return std::llround(v * 1000.0); }
    static std::int64_t deg(double w) noexcept { return std::llround(w * 180.0 / std::numbers::pi); }
    /// HEAD takes 0-359 degrees.
    static std::int64_t heading_deg(double th) noexcept {
        std::int64_t d = std::llround(th * 180.0 / std::numbers::pi) % 360;
        if (d < 0) d += 360;
        return d;
    }

    void enter_velocity_mode() noexcept {
        if (mode_ != motion_mode::velocity) {
            mode_ = motion_mode::velocity;
            trans_ = 0;
            rot_ = 0;
            rot_kind_ = rotation_kind::rate;
        }
        motion_dirty_ = true;
    }
    void zero_set_points() noexcept {
        mode_ = motion_mode::velocity;
        trans_ = 0;
        rot_ = 0;
        rot_kind_ = rotation_kind::rate;
        motion_dirty_ = true;
    }

    command_options opt_;
    // requested
    motion_mode mode_ = motion_mode::none;
    double trans_ = 0;
    double rot_ = 0;
    rotation_kind rot_kind_ = rotation_kind::rate;
    double heading_ = 0;
    double left_ = 0;
    double right_ = 0;
    bool motion_dirty_ = false;
    bool stop_requested_ = false;
    bool e_stop_requested_ = false;
    /// One gripper channel: the latest request, and what was sent when.
    struct gripper_channel {
        arcos::gripper_command requested = arcos::gripper_command::halt;
        bool pending = false;
        arcos::gripper_command sent = arcos::gripper_command::halt;
        bool sent_valid = false;
        seconds sent_at = never;

        void request(arcos::gripper_command c) noexcept {
            requested = c;
            pending = true;
        }
        void forget() noexcept { sent_valid = false; }
        template <class Out>
        void emit(seconds now, seconds again_after, Out& out) {
            if (!pending) return;
            pending = false;
            if (sent_valid && sent == requested && now - sent_at < again_after - 1e-9) return;
            out(arcos::cmd::gripper(requested));
            sent = requested;
            sent_valid = true;
            sent_at = now;
        }
    };
    gripper_channel paddles_{};
    gripper_channel lift_{};
    bool motors_ = false;
    bool motors_requested_ = false;
    // sent
    motion_mode sent_mode_ = motion_mode::none;
    std::int64_t sent_vel_ = 0;
    std::int64_t sent_rot_ = 0;
    rotation_kind sent_rot_kind_ = rotation_kind::rate;
    std::int16_t sent_vel2_ = 0;
    seconds last_motion_sent_ = never;
    seconds last_sent_ = never;
    seconds next_cycle_ = never;
};

}  // namespace borg::body
