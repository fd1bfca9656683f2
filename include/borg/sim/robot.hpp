// borg/sim/robot.hpp - a simulated Pioneer 3-DX in a world: drive,
// odometry, collisions, sonar, gripper, battery.
//
//   borg::sim::world w;   // see world.hpp
//   borg::sim::robot bot{w};
//   bot.enable_motors(true);
//   bot.set_velocity(0.2);              // m/s, as VEL 200 asks
//   for (int i = 0; i != 50; ++i) bot.advance(0.1);
//   bot.odometry().x;                   // about 0.93 m (0.67 s of acceleration)
//
// What it models, all in SI units (m, rad, s; the ARCOS server converts
// from the protocol's mm and degrees):
// - A differential drive, commanded the ARCOS way. Translation: a velocity
//   (VEL), or a distance to cover (MOVE). Rotation: a velocity (RVEL), or a
//   heading to hold (HEAD, DHEAD; in the odometry frame). Or both at once
//   as two wheel speeds (VEL2: wheel mode, which any translation or
//   rotation command leaves). STOP brings both to zero at the normal
//   deceleration; E_STOP at the top deceleration, ignoring motion commands
//   until the robot stands still. Every set point is clamped to the working
//   maxima (SETV, SETRV), and the actual speeds follow their set points
//   within the working acceleration and deceleration (SETA, SETRA): the
//   acceleration while the speed grows in magnitude, the deceleration while
//   it shrinks. MOVE and HEAD run a position servo that brakes in time
//   (v = sqrt(2 * decel * remaining), corrected for the sub-step, capped
//   by the maximum), so they stop on the spot; HEAD turns the short way.
//   The motors start disabled; while they are disabled, motion commands
//   are ignored (and refused: they return false) and the robot brakes at
//   the top deceleration. hold(true) (the watchdog) brakes at the normal
//   deceleration but keeps the set points, which resume on hold(false).
// - Time: advance(dt) runs fixed sub-steps (10 ms by default) and carries
//   the remainder over, in integer nanoseconds, so the motion depends only
//   on the total time, never on how it was cut up. With noise off (the
//   default) everything is exactly repeatable; with noise on it is
//   repeatable for a given seed.
// - Two poses: the true pose in the world frame, and the odometry pose
//   (what the encoders integrate; it starts at 0, 0, 0 and is reset by
//   set_odometry). They differ by the start pose, and, with noise, by
//   wheel slip: the true motion is the commanded motion times (1 + e), e
//   drawn from a normal law.
// - The body is a circle of the robot's radius (250 mm). A step that would
//   take it closer than that to a wall (and closer than it was) is cut
//   short at the point of contact: the robot stops (its speed drops to 0),
//   both stall bits are set (as AMRISim does), and the bumpers that face
//   the wall are pressed. Rotation on the spot is never blocked. Stall
//   clears at the first step that does not push into a wall; the bumpers
//   stay pressed while the wall is within 5 mm. Bumpers follow ARIA's
//   layout: 5 front ones spread over +-67.5 degrees, bumper 0 on the left;
//   5 rear ones likewise around the back, bumper 0 on the right.
// - Sonar: each disc of the robot's ring (ARIA's table: position and
//   direction on the body) casts one ray against the walls; the range is
//   the distance to the first wall, at most 5 m (5 m when nothing is hit).
//   update_sonar() takes the readings from the current pose.
// - The gripper in front: paddles (open, closed, moving) and a lift (up,
//   down, moving), driven by ARCOS's GRIPPER commands; they start open and
//   down. When the paddles finish closing and an object's centre is
//   between them (0.26-0.42 m ahead of the robot's centre, within 0.10 m of
//   its axis), the robot holds it: the object then moves with the gripper.
//   Opening drops it where it is. Two break beams (outer at 0.38 m, inner
//   at 0.30 m) see objects (4 cm radius) between the paddles.
// - A battery that drains slowly (faster while moving), from 13.0 V.
//
// No allocation, no exceptions. The world must outlive the robot.
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <numbers>
#include <span>

#include "borg/body/arcos/commands.hpp"
#include "borg/body/arcos/config_packet.hpp"
#include "borg/body/arcos/robot_params.hpp"
#include "borg/body/arcos/sip.hpp"
#include "borg/body/arcos/sip_encoder.hpp"
#include "borg/select/random.hpp"
#include "borg/sim/geometry.hpp"
#include "borg/sim/world.hpp"
#include "borg/time.hpp"

namespace borg::sim {

/// The working motion limits: what SETV, SETRV, SETA and SETRA change.
struct drive_limits {
    double trans_vel_max = 0;  // m/s
    double trans_accel = 0;    // m/s^2
    double trans_decel = 0;    // m/s^2
    double rot_vel_max = 0;    // rad/s
    double rot_accel = 0;      // rad/s^2
    double rot_decel = 0;      // rad/s^2
};

/// The working limits after power-on: those the CONFIG packet reports by
/// default (1000 mm/s, 300 / 600 mm/s^2, 100 deg/s, 100 / 100 deg/s^2).
[[nodiscard]] constexpr drive_limits default_drive_limits() noexcept {
    constexpr body::arcos::robot_config c{};
    return {c.trans_vel_max / 1000.0, c.trans_accel / 1000.0, c.trans_decel / 1000.0,
            c.rot_vel_max * deg_to_rad, c.rot_accel * deg_to_rad, c.rot_decel * deg_to_rad};
}

/// The absolute maxima: the "top" values of the CONFIG packet. Set points
/// never pass the velocity tops; E_STOP and disabled motors brake at the
/// acceleration tops.
struct drive_tops {
    double trans_vel = 0;  // m/s
    double rot_vel = 0;    // rad/s
    double trans_acc = 0;  // m/s^2
    double rot_acc = 0;    // rad/s^2
};

[[nodiscard]] constexpr drive_tops default_drive_tops() noexcept {
    constexpr body::arcos::robot_config c{};
    return {c.trans_vel_top / 1000.0, c.rot_vel_top * deg_to_rad, c.trans_acc_top / 1000.0,
            c.rot_acc_top * deg_to_rad};
}

/// Where the gripper's parts are, in the robot's frame (x forward), and how
/// fast they move.
struct gripper_options {
    double x_min = 0.26;        // m: the space between the paddles begins ...
    double x_max = 0.42;        // ... and ends this far ahead of the centre
    double half_width = 0.10;   // m: and spans this far to each side
    double outer_beam = 0.38;   // m: x of the outer break beam
    double inner_beam = 0.30;   // m: x of the inner break beam
    double hold_x = 0.31;       // m: where a held object sits
    double object_radius = 0.04;// m: the size objects have for the beams
    double paddle_time = 1.0;   // s: fully open to fully closed
    double lift_time = 2.0;     // s: bottom to top
    std::uint8_t grasp_time = 10;  // 20 ms units (GRIPPER 16 changes it)
};

struct battery_options {
    double start = 13.0;               // V
    double minimum = 10.5;             // V: it drains no further
    double idle_drain = 0.2 / 3600.0;  // V/s
    double moving_drain = 0.8 / 3600.0;// V/s more while moving
};

/// Seeded noise (off by default): wheel slip on the true motion (relative
/// standard deviations) and range noise on sonar (standard deviation, m).
struct noise_options {
    bool enabled = false;
    std::uint64_t seed = 1;
    double trans = 0.02;
    double rot = 0.02;
    double sonar = 0.01;
};

struct robot_options {
    const body::arcos::robot_params* params = &body::arcos::p3dx_sh;
    seconds substep = 0.01;   // s, the integration step (at most the SIP cycle)
    drive_limits limits = default_drive_limits();
    drive_tops tops = default_drive_tops();
    double sonar_max_range = 5.0;  // m
    double bumper_margin = 0.005;  // m: a wall this close presses a bumper
    gripper_options gripper{};
    battery_options battery{};
    noise_options noise{};
};

/// What the gripper is doing.
struct gripper_status {
    double paddles = 0;      // 0 fully open .. 1 fully closed
    int paddle_motion = 0;   // -1 opening, +1 closing, 0 still
    double lift = 0;         // 0 fully down .. 1 fully up
    int lift_motion = 0;     // -1 lowering, +1 raising, 0 still
    int held = -1;           // the index of the held object, -1 none

    [[nodiscard]] constexpr bool paddles_open() const noexcept { return paddle_motion == 0 && paddles <= 0; }
    [[nodiscard]] constexpr bool paddles_closed() const noexcept { return paddle_motion == 0 && paddles >= 1; }
    [[nodiscard]] constexpr bool paddles_moving() const noexcept { return paddle_motion != 0; }
    [[nodiscard]] constexpr bool lift_up() const noexcept { return lift_motion == 0 && lift >= 1; }
    [[nodiscard]] constexpr bool lift_down() const noexcept { return lift_motion == 0 && lift <= 0; }
    [[nodiscard]] constexpr bool lift_moving() const noexcept { return lift_motion != 0; }
};

/// How translation is commanded.
enum class translation_mode : std::uint8_t { velocity, distance };
/// How rotation is commanded.
enum class rotation_mode : std::uint8_t { velocity, heading };

class robot {
public:
    static constexpr std::size_t max_sonar = body::arcos::max_sonar;
    static constexpr std::int64_t ns_per_second = 1'000'000'000;

    explicit robot(const world& w, const robot_options& o = {}) noexcept : world_(&w), opt_(o) {
        if (!(opt_.substep > 0) || opt_.substep > 1.0) opt_.substep = 0.01;
        substep_ns_ = static_cast<std::int64_t>(std::llround(opt_.substep * ns_per_second));
        if (substep_ns_ <= 0) substep_ns_ = 10'000'000;
        reset();
    }

    /// Back to power-on: the start pose, odometry 0, motors off, default
    /// limits, objects where the world puts them, gripper open and down,
    /// battery full, noise re-seeded.
    void reset() noexcept {
        true_ = world_->start;
        odo_ = {};
        v_ = w_ = 0;
        clear_set_points();
        motors_ = false;
        hold_ = false;
        estop_ = false;
        stalled_ = false;
        front_bumpers_ = rear_bumpers_ = 0;
        limits_ = opt_.limits;
        sonar_on_ = true;
        ranges_.fill(opt_.sonar_max_range);
        battery_ = opt_.battery.start;
        battery_override_ = 0;
        digout_ = 0;
        gripper_ = {};
        grasp_time_ = opt_.gripper.grasp_time;
        lift_timer_ = 0;
        gripper_value_for_ = 0;
        const auto objs = world_->objects();
        object_count_ = objs.size();
        for (std::size_t i = 0; i != object_count_; ++i) objects_[i] = objs[i].position;
        rng_.seed(opt_.noise.seed);
        has_spare_ = false;
        time_ns_ = 0;
        accum_ns_ = 0;
        update_contacts();
    }

    // ------------------------------------------------------------ commands

    /// ENABLE. Disabling clears the set points and brakes hard.
    void enable_motors(bool on) noexcept {
        if (!on) clear_set_points();
        motors_ = on;
    }
    /// VEL: translational velocity, m/s. False if ignored (motors off, e-stop).
    bool set_velocity(double v) noexcept {
        if (!accepts_motion()) return false;
        leave_wheel_mode();
        trans_mode_ = translation_mode::velocity;
        v_cmd_ = v;
        return true;
    }
    /// RVEL: rotational velocity, rad/s, counter-clockwise.
    bool set_rot_velocity(double w) noexcept {
        if (!accepts_motion()) return false;
        leave_wheel_mode();
        rot_mode_ = rotation_mode::velocity;
        w_cmd_ = w;
        return true;
    }
    /// VEL2: the wheel speeds, m/s; turned into translation and rotation by
    /// the robot's DiffConvFactor.
    bool set_wheel_velocities(double left, double right) noexcept {
        if (!accepts_motion()) return false;
        wheel_mode_ = true;
        wheel_v_ = (left + right) / 2.0;
        wheel_w_ = (right - left) * 1000.0 / 2.0 * opt_.params->diff_conv;
        return true;
    }
    /// HEAD: turn to and hold this heading of the odometry frame, rad.
    bool set_heading(double th) noexcept {
        if (!accepts_motion()) return false;
        leave_wheel_mode();
        rot_mode_ = rotation_mode::heading;
        heading_target_ = normalize_angle(th);
        return true;
    }
    /// DHEAD: turn by this much from the current heading, rad.
    bool turn_by(double dth) noexcept {
        if (!accepts_motion()) return false;
        return set_heading(odo_.th + dth);
    }
    /// MOVE: drive this far (m, + forward) along the heading, then stop.
    bool move_by(double d) noexcept {
        if (!accepts_motion()) return false;
        leave_wheel_mode();
        trans_mode_ = translation_mode::distance;
        move_target_ = d;
        travelled_ = 0;
        return true;
    }
    /// STOP: both set points to zero, normal deceleration.
    bool stop() noexcept {
        if (estop_) return false;
        clear_set_points();
        return true;
    }
    /// E_STOP: both set points to zero, top deceleration; motion commands
    /// are ignored until the robot stands still.
    void e_stop() noexcept {
        clear_set_points();
        estop_ = v_ != 0 || w_ != 0;
    }

    /// SETV (m/s, clamped to the top; a negative value is ignored).
    void set_max_velocity(double v) noexcept {
        if (v >= 0) limits_.trans_vel_max = v < opt_.tops.trans_vel ? v : opt_.tops.trans_vel;
    }
    /// SETRV (rad/s, clamped to the top; a negative value is ignored).
    void set_max_rot_velocity(double w) noexcept {
        if (w >= 0) limits_.rot_vel_max = w < opt_.tops.rot_vel ? w : opt_.tops.rot_vel;
    }
    /// SETA: a > 0 sets the acceleration, a < 0 the deceleration (its
    /// magnitude), m/s^2, clamped to the top; 0 is ignored.
    void set_trans_accel(double a) noexcept { set_rate(a, limits_.trans_accel, limits_.trans_decel, opt_.tops.trans_acc); }
    /// SETRA, likewise, rad/s^2.
    void set_rot_accel(double a) noexcept { set_rate(a, limits_.rot_accel, limits_.rot_decel, opt_.tops.rot_acc); }
    /// The limits back to their power-on values.
    void reset_limits() noexcept { limits_ = opt_.limits; }

    /// The watchdog: while held, the robot brakes to a stop (normal
    /// deceleration) but keeps its set points; they resume when released.
    void hold(bool on) noexcept { hold_ = on; }

    /// SETO: the odometry pose becomes `p` (0, 0, 0 by default).
    void set_odometry(pose2 p = {}) noexcept {
        odo_ = {p.x, p.y, normalize_angle(p.th)};
    }
    /// SIM_SET_POSE: move the robot itself (the odometry does not notice).
    void set_true_pose(pose2 p) noexcept {
        true_ = {p.x, p.y, normalize_angle(p.th)};
        carry_held_object();
        update_contacts();
    }

    /// SONAR: all sonar on or off.
    void set_sonar(bool on) noexcept { sonar_on_ = on; }
    /// BATTEST: report this voltage instead (0: the simulated one).
    void set_battery_override(double volts) noexcept { battery_override_ = volts > 0 ? volts : 0; }
    /// DIGOUT: `mask` picks the bits that change to `values`.
    void set_digout(std::uint8_t mask, std::uint8_t values) noexcept {
        digout_ = static_cast<std::uint8_t>((digout_ & ~mask) | (values & mask));
    }

    /// GRIPPER.
    void gripper(body::arcos::gripper_command c) noexcept {
        using gc = body::arcos::gripper_command;
        switch (c) {
            case gc::open: open_paddles(); break;
            case gc::close: close_paddles(); break;
            case gc::stop: gripper_.paddle_motion = 0; break;
            case gc::lift_up: move_lift(+1); break;
            case gc::lift_down: move_lift(-1); break;
            case gc::lift_stop: gripper_.lift_motion = 0; break;
            case gc::store:
                close_paddles();
                move_lift(+1);
                break;
            case gc::deploy:
                open_paddles();
                move_lift(-1);
                break;
            case gc::halt:
                gripper_.paddle_motion = 0;
                gripper_.lift_motion = 0;
                break;
            case gc::pressure:
            case gc::lift_carry: gripper_value_for_ = static_cast<std::uint8_t>(c); return;
        }
        gripper_value_for_ = 0;
    }
    /// GRIPPERVAL: the value for the last GRIPPER 16 (grasp time) or 17
    /// (lift travel: this many 20 ms units, + up, - down).
    void gripper_value(int v) noexcept {
        if (gripper_value_for_ == static_cast<std::uint8_t>(body::arcos::gripper_command::pressure)) {
            grasp_time_ = static_cast<std::uint8_t>(v < 0 ? 0 : (v > 255 ? 255 : v));
        } else if (gripper_value_for_ == static_cast<std::uint8_t>(body::arcos::gripper_command::lift_carry)) {
            if (v != 0) {
                move_lift(v > 0 ? +1 : -1);
                lift_timer_ = (v < 0 ? -v : v) * 0.02;
            }
        }
        gripper_value_for_ = 0;
    }

    // ------------------------------------------------------------ time

    /// Runs the simulation dt seconds on (in whole sub-steps; the rest is
    /// carried to the next call). A negative or non-finite dt does nothing.
    void advance(seconds dt) noexcept {
        if (!(dt > 0) || !std::isfinite(dt) || dt > 1e6) return;
        advance_ns(static_cast<std::int64_t>(std::llround(dt * ns_per_second)));
    }
    void advance_ns(std::int64_t ns) noexcept {
        if (ns <= 0) return;
        accum_ns_ += ns;
        const double h = static_cast<double>(substep_ns_) / ns_per_second;
        while (accum_ns_ >= substep_ns_) {
            tick(h);
            accum_ns_ -= substep_ns_;
            time_ns_ += substep_ns_;
        }
    }
    /// Simulated time so far (whole sub-steps), s.
    [[nodiscard]] seconds time() const noexcept { return static_cast<double>(time_ns_) / ns_per_second; }
    [[nodiscard]] std::int64_t time_ns() const noexcept { return time_ns_; }
    [[nodiscard]] seconds substep() const noexcept { return static_cast<double>(substep_ns_) / ns_per_second; }

    // ------------------------------------------------------------ state

    [[nodiscard]] const pose2& true_pose() const noexcept { return true_; }
    [[nodiscard]] const pose2& odometry() const noexcept { return odo_; }
    /// The actual speeds (what the wheels do), m/s and rad/s.
    [[nodiscard]] double velocity() const noexcept { return v_; }
    [[nodiscard]] double rot_velocity() const noexcept { return w_; }
    [[nodiscard]] body::arcos::wheel_speeds wheel_speeds() const noexcept {
        const double spread = opt_.params->diff_conv > 0 ? w_ / opt_.params->diff_conv / 1000.0 : 0.0;
        return {v_ - spread, v_ + spread};
    }
    [[nodiscard]] bool moving() const noexcept { return v_ != 0 || w_ != 0; }
    [[nodiscard]] bool motors_enabled() const noexcept { return motors_; }
    [[nodiscard]] bool held() const noexcept { return hold_; }
    [[nodiscard]] bool e_stopping() const noexcept { return estop_; }
    [[nodiscard]] bool stalled() const noexcept { return stalled_; }
    [[nodiscard]] std::uint8_t front_bumpers() const noexcept { return front_bumpers_; }
    [[nodiscard]] std::uint8_t rear_bumpers() const noexcept { return rear_bumpers_; }
    [[nodiscard]] const drive_limits& limits() const noexcept { return limits_; }
    [[nodiscard]] const drive_tops& tops() const noexcept { return opt_.tops; }
    [[nodiscard]] translation_mode translation() const noexcept { return trans_mode_; }
    [[nodiscard]] rotation_mode rotation() const noexcept { return rot_mode_; }
    [[nodiscard]] bool wheel_mode() const noexcept { return wheel_mode_; }
    /// The heading the servo holds (odometry frame, rad), when rotation() is heading.
    [[nodiscard]] double heading_target() const noexcept { return heading_target_; }
    /// Set points as commanded (m/s, rad/s) in velocity modes.
    [[nodiscard]] double velocity_set_point() const noexcept { return wheel_mode_ ? wheel_v_ : v_cmd_; }
    [[nodiscard]] double rot_velocity_set_point() const noexcept { return wheel_mode_ ? wheel_w_ : w_cmd_; }

    [[nodiscard]] bool sonar_on() const noexcept { return sonar_on_; }
    [[nodiscard]] std::size_t sonar_count() const noexcept {
        return opt_.params->sonar.size() < max_sonar ? opt_.params->sonar.size() : max_sonar;
    }
    /// The last reading of sonar i (m), from the last update_sonar().
    [[nodiscard]] double sonar_range(std::size_t i) const noexcept { return i < max_sonar ? ranges_[i] : 0.0; }
    /// Takes a reading of every sonar from the current true pose.
    void update_sonar() noexcept {
        const auto discs = opt_.params->sonar;
        for (std::size_t i = 0; i != sonar_count(); ++i) {
            const auto& d = discs[i];
            const vec2 origin = true_.to_world({d.x(), d.y()});
            double r = cast(origin, true_.th + d.heading());
            if (opt_.noise.enabled && opt_.noise.sonar > 0) r += gauss() * opt_.noise.sonar;
            ranges_[i] = r < 0 ? 0 : (r > opt_.sonar_max_range ? opt_.sonar_max_range : r);
        }
    }
    /// The distance (m) from `origin` along heading `th` to the first wall,
    /// at most the sonar's maximum range.
    [[nodiscard]] double cast(vec2 origin, double th) const noexcept {
        const vec2 dir = direction(th);
        double best = opt_.sonar_max_range;
        for (const auto& s : world_->walls()) {
            const double t = ray_cast(origin, dir, s);
            if (t >= 0 && t < best) best = t;
        }
        return best;
    }

    [[nodiscard]] double battery() const noexcept { return battery_override_ > 0 ? battery_override_ : battery_; }
    [[nodiscard]] std::uint8_t digout() const noexcept { return digout_; }

    [[nodiscard]] const gripper_status& gripper_state() const noexcept { return gripper_; }
    [[nodiscard]] std::uint8_t grasp_time() const noexcept { return grasp_time_; }
    /// Where object i of the world is now.
    [[nodiscard]] vec2 object_position(std::size_t i) const noexcept { return i < object_count_ ? objects_[i] : vec2{}; }
    [[nodiscard]] std::size_t object_count() const noexcept { return object_count_; }
    /// The index of the held object, or -1.
    [[nodiscard]] int held_object() const noexcept { return gripper_.held; }
    /// Whether a point lies in the space between the paddles.
    [[nodiscard]] bool between_paddles(vec2 p) const noexcept {
        const vec2 l = true_.to_local(p);
        const auto& g = opt_.gripper;
        return l.x >= g.x_min && l.x <= g.x_max && std::fabs(l.y) <= g.half_width;
    }
    /// Where a gripped object sits, in the world.
    [[nodiscard]] vec2 gripper_point() const noexcept { return true_.to_world({opt_.gripper.hold_x, 0}); }

    /// GRIP_STATE as p2os reads it: paddles 0x01 open, 0x02 closed, 0x04
    /// moving; lift 0x10 up, 0x20 down, 0x40 moving, 0x30 stopped between.
    [[nodiscard]] std::uint8_t grip_state_bits() const noexcept {
        std::uint8_t b = 0;
        if (gripper_.paddles_moving()) {
            b |= 0x04;
        } else if (gripper_.paddles <= 0) {
            b |= 0x01;
        } else if (gripper_.paddles >= 1) {
            b |= 0x02;
        }
        if (gripper_.lift_moving()) {
            b |= 0x40;
        } else if (gripper_.lift >= 1) {
            b |= 0x10;
        } else if (gripper_.lift <= 0) {
            b |= 0x20;
        } else {
            b |= 0x30;
        }
        return b;
    }
    /// DIGIN of a Pioneer gripper, read the way ARIA's user-I/O gripper and
    /// p2os do: bit 0 clear = paddles fully open, bit 1 clear = lift at the
    /// top or bottom, bit 2 / 3 set = outer / inner beam broken, bits 4 and
    /// 5 clear = left and right paddle touch (closed, or on an object).
    [[nodiscard]] std::uint8_t digin_bits() const noexcept {
        std::uint8_t b = 0;
        if (!gripper_.paddles_open()) b |= 0x01;
        if (!(gripper_.lift_up() || gripper_.lift_down())) b |= 0x02;
        const auto& g = opt_.gripper;
        for (std::size_t i = 0; i != object_count_; ++i) {
            const vec2 l = true_.to_local(objects_[i]);
            if (std::fabs(l.y) > g.half_width) continue;
            if (std::fabs(l.x - g.outer_beam) <= g.object_radius) b |= 0x04;
            if (std::fabs(l.x - g.inner_beam) <= g.object_radius) b |= 0x08;
        }
        if (!gripper_.paddles_closed()) b |= 0x30;
        return b;
    }

    /// What the SIP reports, in the units of robot_report.
    [[nodiscard]] body::arcos::robot_report report() const noexcept {
        body::arcos::robot_report r;
        r.x = odo_.x;
        r.y = odo_.y;
        r.th = odo_.th;
        body::arcos::set_motion(r, v_, w_, *opt_.params);
        r.battery = battery();
        r.left_stall = r.right_stall = stalled_;
        r.front_bumpers = front_bumpers_;
        r.rear_bumpers = rear_bumpers_;
        r.control = rot_mode_ == rotation_mode::heading && !wheel_mode_ ? heading_target_ : odo_.th;
        r.motors_enabled = motors_;
        r.sonar_arrays = sonar_on_ ? 0x0F : 0;
        r.grip_state = grip_state_bits();
        r.digin = digin_bits();
        r.digout = digout_;
        r.charge = body::arcos::charge_state::not_charging;
        return r;
    }

    [[nodiscard]] const world& world_map() const noexcept { return *world_; }
    [[nodiscard]] const robot_options& options() const noexcept { return opt_; }
    [[nodiscard]] const body::arcos::robot_params& params() const noexcept { return *opt_.params; }
    [[nodiscard]] double radius() const noexcept { return opt_.params->radius / 1000.0; }

private:
    [[nodiscard]] bool accepts_motion() const noexcept { return motors_ && !estop_; }

    void clear_set_points() noexcept {
        wheel_mode_ = false;
        wheel_v_ = wheel_w_ = 0;
        trans_mode_ = translation_mode::velocity;
        rot_mode_ = rotation_mode::velocity;
        v_cmd_ = w_cmd_ = 0;
        move_target_ = travelled_ = 0;
        heading_target_ = odo_.th;
    }
    /// A translation or rotation command ends wheel mode; the other half
    /// keeps going at the speed the wheels gave it.
    void leave_wheel_mode() noexcept {
        if (!wheel_mode_) return;
        wheel_mode_ = false;
        trans_mode_ = translation_mode::velocity;
        rot_mode_ = rotation_mode::velocity;
        v_cmd_ = wheel_v_;
        w_cmd_ = wheel_w_;
    }
    static void set_rate(double a, double& accel, double& decel, double top) noexcept {
        if (!(a == a) || a == 0) return;
        const double m = a < 0 ? -a : a;
        (a > 0 ? accel : decel) = m < top ? m : top;
    }

    /// From `cur` towards `want`: by `accel` * h while the magnitude grows,
    /// by `decel` * h while it shrinks.
    [[nodiscard]] static double ramp(double cur, double want, double accel, double decel, double h) noexcept {
        if (cur == want) return want;
        const bool growing = (cur >= 0 && want > cur) || (cur <= 0 && want < cur);
        const double step = (growing ? accel : decel) * h;
        if (want > cur) return cur + step < want ? cur + step : want;
        return cur - step > want ? cur - step : want;
    }
    /// The speed that brings a servo to rest at `remaining`, braking at
    /// decel in steps of h: the v for which v h + (v - decel h) h + ... =
    /// v^2 / (2 decel) + v h / 2 covers exactly the distance left.
    [[nodiscard]] static double servo(double remaining, double max, double decel, double h) noexcept {
        const double d = remaining < 0 ? -remaining : remaining;
        double m = decel > 0 ? decel * (std::sqrt(h * h / 4 + 2.0 * d / decel) - h / 2) : 0.0;
        if (m > max) m = max;
        if (m > d / h) m = d / h;
        return remaining < 0 ? -m : m;
    }
    [[nodiscard]] static double clamp_abs(double v, double a, double b) noexcept {
        const double m = a < b ? a : b;
        return v > m ? m : (v < -m ? -m : v);
    }

    void tick(double h) noexcept {
        tick_battery(h);
        tick_gripper(h);
        tick_drive(h);
        carry_held_object();
    }

    void tick_battery(double h) noexcept {
        const auto& b = opt_.battery;
        battery_ -= (b.idle_drain + (moving() ? b.moving_drain : 0.0)) * h;
        if (battery_ < b.minimum) battery_ = b.minimum;
    }

    void tick_drive(double h) noexcept {
        double v_want = 0, w_want = 0;
        if (motors_ && !estop_ && !hold_) {
            if (wheel_mode_) {
                v_want = wheel_v_;
                w_want = wheel_w_;
            } else {
                v_want = trans_mode_ == translation_mode::velocity
                             ? v_cmd_
                             : servo(move_target_ - travelled_, limits_.trans_vel_max, limits_.trans_decel, h);
                w_want = rot_mode_ == rotation_mode::velocity
                             ? w_cmd_
                             : servo(normalize_angle(heading_target_ - odo_.th), limits_.rot_vel_max,
                                     limits_.rot_decel, h);
            }
        }
        v_want = clamp_abs(v_want, limits_.trans_vel_max, opt_.tops.trans_vel);
        w_want = clamp_abs(w_want, limits_.rot_vel_max, opt_.tops.rot_vel);
        const bool hard = !motors_ || estop_;
        v_ = ramp(v_, v_want, limits_.trans_accel, hard ? opt_.tops.trans_acc : limits_.trans_decel, h);
        w_ = ramp(w_, w_want, limits_.rot_accel, hard ? opt_.tops.rot_acc : limits_.rot_decel, h);

        // The motion of this step: odometry sees the wheels, the true pose slips.
        double ds = v_ * h;
        const double dth = w_ * h;
        double ds_true = ds, dth_true = dth;
        if (opt_.noise.enabled) {
            if (ds != 0) ds_true *= 1.0 + gauss() * opt_.noise.trans;
            if (dth != 0) dth_true *= 1.0 + gauss() * opt_.noise.rot;
        }
        const vec2 from = true_.position();
        const vec2 to = from + direction(true_.th + dth_true / 2) * ds_true;
        stalled_ = false;
        if (ds_true != 0 && collides(from, to)) {
            // Cut the step at the contact point.
            double lo = 0, hi = 1;
            for (int i = 0; i != 30; ++i) {
                const double mid = (lo + hi) / 2;
                (collides(from, from + (to - from) * mid) ? hi : lo) = mid;
            }
            ds *= lo;
            ds_true *= lo;
            v_ = 0;
            stalled_ = true;
        }
        const double th_mid_true = true_.th + dth_true / 2;
        true_.x += ds_true * std::cos(th_mid_true);
        true_.y += ds_true * std::sin(th_mid_true);
        true_.th = normalize_angle(true_.th + dth_true);
        const double th_mid = odo_.th + dth / 2;
        odo_.x += ds * std::cos(th_mid);
        odo_.y += ds * std::sin(th_mid);
        odo_.th = normalize_angle(odo_.th + dth);
        travelled_ += ds;

        // Servos that have arrived rest.
        if (!wheel_mode_ && trans_mode_ == translation_mode::distance) {
            const double left = move_target_ - travelled_;
            if ((left < 0 ? -left : left) < 0.0005 && (v_ < 0 ? -v_ : v_) <= limits_.trans_accel * h + 1e-12) {
                trans_mode_ = translation_mode::velocity;
                v_cmd_ = 0;
                v_ = 0;
            }
        }
        if (!wheel_mode_ && rot_mode_ == rotation_mode::heading) {
            const double err = normalize_angle(heading_target_ - odo_.th);
            if ((err < 0 ? -err : err) < 0.0005 && (w_ < 0 ? -w_ : w_) <= limits_.rot_accel * h + 1e-12) w_ = 0;
        }
        if (estop_ && v_ == 0 && w_ == 0) estop_ = false;
        update_contacts();
    }

    /// Whether moving the body from `from` to `to` pushes it into a wall.
    [[nodiscard]] bool collides(vec2 from, vec2 to) const noexcept {
        const double r = radius();
        for (const auto& s : world_->walls()) {
            const double d = distance(s, to);
            if (d < r && d < distance(s, from) - 1e-9) return true;
        }
        return false;
    }

    /// The bumpers pressed by walls within the margin.
    void update_contacts() noexcept {
        front_bumpers_ = rear_bumpers_ = 0;
        const double reach = radius() + opt_.bumper_margin;
        const vec2 p = true_.position();
        for (const auto& s : world_->walls()) {
            const vec2 c = closest_point(s, p);
            if (distance(c, p) > reach) continue;
            const vec2 d = c - p;
            const double a = normalize_angle(std::atan2(d.y, d.x) - true_.th);
            const auto bit = [](double ang, std::uint8_t n) -> std::uint8_t {
                constexpr double range = 135.0 * deg_to_rad;  // ARIA's bumper spread
                if (n == 0 || std::fabs(ang) > range / 2) return 0;
                int i = static_cast<int>(std::floor((range / 2 - ang) / (range / n)));
                i = i < 0 ? 0 : (i >= n ? n - 1 : i);
                return static_cast<std::uint8_t>(1u << i);
            };
            front_bumpers_ |= bit(a, opt_.params->front_bumpers);
            rear_bumpers_ |= bit(normalize_angle(a - std::numbers::pi), opt_.params->rear_bumpers);
        }
    }

    // ------------------------------------------------------------ gripper

    void open_paddles() noexcept {
        gripper_.held = -1;  // the object stays where it is
        gripper_.paddle_motion = gripper_.paddles > 0 ? -1 : 0;
    }
    void close_paddles() noexcept { gripper_.paddle_motion = gripper_.paddles < 1 ? +1 : 0; }
    void move_lift(int dir) noexcept {
        lift_timer_ = 0;
        gripper_.lift_motion = (dir > 0 && gripper_.lift < 1) || (dir < 0 && gripper_.lift > 0) ? dir : 0;
    }

    void tick_gripper(double h) noexcept {
        const auto& g = opt_.gripper;
        if (gripper_.paddle_motion != 0) {
            gripper_.paddles += gripper_.paddle_motion * h / (g.paddle_time > 0 ? g.paddle_time : h);
            if (gripper_.paddles >= 1) {
                gripper_.paddles = 1;
                gripper_.paddle_motion = 0;
                grasp();
            } else if (gripper_.paddles <= 0) {
                gripper_.paddles = 0;
                gripper_.paddle_motion = 0;
            }
        }
        if (gripper_.lift_motion != 0) {
            gripper_.lift += gripper_.lift_motion * h / (g.lift_time > 0 ? g.lift_time : h);
            if (lift_timer_ > 0) {
                lift_timer_ -= h;
                if (lift_timer_ <= 1e-12) {
                    lift_timer_ = 0;
                    gripper_.lift_motion = 0;
                }
            }
            if (gripper_.lift >= 1) {
                gripper_.lift = 1;
                gripper_.lift_motion = 0;
            } else if (gripper_.lift <= 0) {
                gripper_.lift = 0;
                gripper_.lift_motion = 0;
            }
        }
    }
    /// The paddles just closed: take the object between them nearest the grip point.
    void grasp() noexcept {
        if (gripper_.held >= 0) return;
        const vec2 grip = gripper_point();
        double best = 1e300;
        for (std::size_t i = 0; i != object_count_; ++i) {
            if (!between_paddles(objects_[i])) continue;
            const double d = distance(objects_[i], grip);
            if (d < best) {
                best = d;
                gripper_.held = static_cast<int>(i);
            }
        }
        carry_held_object();
    }
    void carry_held_object() noexcept {
        if (gripper_.held >= 0) objects_[static_cast<std::size_t>(gripper_.held)] = gripper_point();
    }

    /// A normal deviate (Box-Muller on the seeded generator).
    double gauss() noexcept {
        if (has_spare_) {
            has_spare_ = false;
            return spare_;
        }
        double u1 = rng_.uniform();
        const double u2 = rng_.uniform();
        if (u1 < 1e-300) u1 = 1e-300;
        const double m = std::sqrt(-2.0 * std::log(u1));
        spare_ = m * std::sin(2 * std::numbers::pi * u2);
        has_spare_ = true;
        return m * std::cos(2 * std::numbers::pi * u2);
    }

    const world* world_;
    robot_options opt_;
    std::int64_t substep_ns_ = 10'000'000;
    std::int64_t time_ns_ = 0;
    std::int64_t accum_ns_ = 0;

    pose2 true_{};
    pose2 odo_{};
    double v_ = 0, w_ = 0;

    bool wheel_mode_ = false;
    double wheel_v_ = 0, wheel_w_ = 0;
    translation_mode trans_mode_ = translation_mode::velocity;
    rotation_mode rot_mode_ = rotation_mode::velocity;
    double v_cmd_ = 0, w_cmd_ = 0;
    double move_target_ = 0, travelled_ = 0;
    double heading_target_ = 0;
    bool motors_ = false;
    bool hold_ = false;
    bool estop_ = false;
    drive_limits limits_{};

    bool stalled_ = false;
    std::uint8_t front_bumpers_ = 0;
    std::uint8_t rear_bumpers_ = 0;

    bool sonar_on_ = true;
    std::array<double, max_sonar> ranges_{};

    double battery_ = 13.0;
    double battery_override_ = 0;
    std::uint8_t digout_ = 0;

    gripper_status gripper_{};
    std::uint8_t grasp_time_ = 10;
    double lift_timer_ = 0;
    std::uint8_t gripper_value_for_ = 0;
    std::array<vec2, world::max_objects> objects_{};
    std::size_t object_count_ = 0;

    select::splitmix64 rng_{};
    double spare_ = 0;
    bool has_spare_ = false;
};

}  // namespace borg::sim
