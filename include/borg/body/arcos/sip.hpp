// borg/body/arcos/sip.hpp - the standard SIP read into a robot state in SI units.
//
//   borg::body::arcos::robot_state s;                  // keep it: sonar ranges persist
//   if (decode_sip(p, borg::body::arcos::p3dx_sh, s) == sip_status::ok) use(s.vel, s.sonar[3]);
//
// The standard server information packet (type 0x3_, 0x32 stopped and 0x33
// moving on ARCOS; AMRISim always sends 0x32) comes every SIP cycle. Its data:
//   XPOS uint, YPOS uint      odometry counters: 15 bits count, x DistConvFactor = mm
//   THPOS int                 heading, x AngleConvFactor = rad
//   L VEL int, R VEL int      wheel speeds, x VelConvFactor = mm/s
//   BATTERY byte              decivolts
//   STALL AND BUMPERS uint    bit 0 left stall, 1-7 rear bumpers, 8 right stall, 9-15 front bumpers
//   CONTROL int               old heading set point (angle units)
//   FLAGS uint                bit 0 motors on, 1-4 sonar arrays on, 5 e-stop (as ARIA reads it),
//                             7-8 ledge IRs, 9 joystick button, 10 charger power good
//   COMPASS byte              2-degree units, 0 none
//   SONAR COUNT byte, then that many (NUMBER byte, RANGE uint x RangeConvFactor = mm)
// then fields that older firmware leaves out, read while bytes remain (ARIA's
// rule; a field that does not fit ends the reading): GRIP_STATE, ANPORT,
// ANALOG, DIGIN, DIGOUT (bytes), BATTERYX10 (uint, decivolts), CHARGESTATE
// (byte, -1 unknown), ROTVEL (int, 0.1 deg/s), FAULTFLAGS (uint), LATVEL
// (int, mm/s), TEMPERATURE (signed byte, deg C; AMRISim sends -127 for
// none), STATE OF CHARGE (byte, %), uC time (uint32, us), FLAGS3 (uint32).
// Without BATTERYX10 the battery comes from BATTERY; without ROTVEL the
// rotation comes from the wheel speeds and DiffConvFactor.
//
// decode_sip() updates a robot_state in place: every field is rewritten
// except the sonar ranges, which keep their last reading; `fresh` marks
// the sonar read in this SIP. XPOS/YPOS wrap every 0x8000 units; feed the
// state to an odometry (odometry.hpp) for a continuous pose.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <numbers>

#include "borg/body/arcos/packet.hpp"
#include "borg/body/arcos/robot_params.hpp"

namespace borg::body::arcos {

/// CHARGESTATE.
enum class charge_state : std::int8_t {
    unknown = -1,
    not_charging = 0,
    bulk = 1,
    overcharge = 2,
    float_charge = 3,
    balance = 4,
};

/// The gripper paddles, from GRIP_STATE bits 0-2 (Pioneer gripper, as p2os reads them).
enum class paddle_state : std::uint8_t { none, open, closed, moving, error };
/// The gripper lift, from GRIP_STATE bits 4-6.
enum class lift_state : std::uint8_t { none, up, down, moving, between };

[[nodiscard]] constexpr paddle_state paddles_of(std::uint8_t grip_state) noexcept {
    const bool open = grip_state & 0x01, closed = grip_state & 0x02, moving = grip_state & 0x04;
    if (moving) return paddle_state::moving;
    if (open && closed) return paddle_state::error;
    if (open) return paddle_state::open;
    if (closed) return paddle_state::closed;
    return paddle_state::none;
}
[[nodiscard]] constexpr lift_state lift_of(std::uint8_t grip_state) noexcept {
    const bool up = grip_state & 0x10, down = grip_state & 0x20, moving = grip_state & 0x40;
    if (moving) return lift_state::moving;
    if (up && down) return lift_state::between;
    if (up) return lift_state::up;
    if (down) return lift_state::down;
    return lift_state::none;
}

/// DIGIN bits of a Pioneer gripper.
inline constexpr std::uint8_t digin_outer_beam = 0x04;     // set: outer break-beam broken
inline constexpr std::uint8_t digin_inner_beam = 0x08;     // set: inner break-beam broken
inline constexpr std::uint8_t digin_left_paddle = 0x10;    // clear: left paddle touches
inline constexpr std::uint8_t digin_right_paddle = 0x20;   // clear: right paddle touches

/// The optional fields after the sonar readings, in the order they come.
enum class sip_tail : std::uint8_t {
    grip_state,
    anport,
    analog,
    digin,
    digout,
    battery_x10,
    charge_state,
    rot_vel,
    fault_flags,
    lat_vel,
    temperature,
    state_of_charge,
    uc_time,
    flags3,
};
inline constexpr std::size_t sip_tail_count = 14;
/// The size in bytes of each optional field.
inline constexpr std::array<std::uint8_t, sip_tail_count> sip_tail_sizes{1, 1, 1, 1, 1, 2, 1, 2, 2, 2, 1, 1, 4, 4};

/// Sonar numbers a SIP can carry.
inline constexpr std::size_t max_sonar = 32;

struct sonar_reading {
    double range = 0;       // m
    bool fresh = false;     // read in the last SIP
    bool seen = false;      // read in some SIP
    std::uint16_t raw = 0;  // the range as sent (range_conv units): orders readings without a double compare
};

[[nodiscard]] constexpr bool is_sip_type(std::uint8_t type) noexcept { return (type & 0xF0) == 0x30; }

struct robot_state {
    std::uint8_t type = 0;     // 0x30-0x3F

    // Pose from this SIP's counters alone (see odometry for a continuous one).
    std::uint16_t xpos = 0;    // XPOS & 0x7FFF
    std::uint16_t ypos = 0;    // YPOS & 0x7FFF
    std::int16_t thpos = 0;    // THPOS as sent
    double x = 0;              // m, xpos x DistConvFactor (wraps)
    double y = 0;              // m
    double th = 0;             // rad, in (-pi, pi]

    double left_vel = 0;       // m/s
    double right_vel = 0;      // m/s
    double vel = 0;            // m/s, mean of the wheels
    double rot_vel = 0;        // rad/s, counter-clockwise positive
    bool rot_vel_reported = false;  // from ROTVEL (else from the wheels)

    double battery = 0;        // V
    bool battery_x10 = false;  // from BATTERYX10 (else from BATTERY)

    std::uint16_t stall_bumpers = 0;  // STALL AND BUMPERS as sent
    bool left_stall = false;
    bool right_stall = false;
    std::uint8_t front_bumpers = 0;   // bit i: front bumper i touches
    std::uint8_t rear_bumpers = 0;

    std::int16_t control_raw = 0;
    double control = 0;        // rad: CONTROL x AngleConvFactor

    std::uint16_t flags = 0;   // FLAGS as sent
    bool motors_enabled = false;
    std::uint8_t sonar_arrays = 0;  // FLAGS bits 1-4, as bits 0-3
    bool sonar_on = false;          // any array on
    bool estop = false;             // FLAGS bit 5
    bool charger_power_good = false;// FLAGS bit 10

    std::uint8_t compass_raw = 0;
    bool has_compass = false;  // compass_raw in 1..180
    double compass = 0;        // rad, compass_raw x 2 degrees

    std::uint8_t sonar_count = 0;    // readings in this SIP
    std::uint8_t sonar_ignored = 0;  // of them, with a number >= max_sonar
    std::array<sonar_reading, max_sonar> sonar{};

    // The optional tail: tail_fields of them came (in sip_tail order).
    std::uint8_t tail_fields = 0;
    std::uint8_t grip_state = 0;
    paddle_state paddles = paddle_state::none;
    lift_state lift = lift_state::none;
    std::uint8_t anport = 0;
    std::uint8_t analog = 0;
    std::uint8_t digin = 0;
    std::uint8_t digout = 0;
    arcos::charge_state charge = arcos::charge_state::unknown;
    std::int8_t charge_raw = -1;
    std::uint16_t fault_flags = 0;
    double lat_vel = 0;            // m/s
    std::int8_t temperature = 0;   // deg C
    std::uint8_t state_of_charge = 0;  // %
    std::uint32_t uc_time = 0;     // us
    std::uint32_t flags3 = 0;

    /// Whether the SIP carried an optional field.
    [[nodiscard]] constexpr bool has(sip_tail f) const noexcept { return static_cast<std::uint8_t>(f) < tail_fields; }
};

enum class sip_status : std::uint8_t {
    ok,
    not_a_sip,  // type not 0x30-0x3F; the state is unchanged
    too_short,  // the fixed fields or the sonar readings the count promises are missing; unchanged
};

namespace detail {

/// An angle in (-pi, pi].
[[nodiscard]] constexpr double normalize_angle(double a) noexcept {
    constexpr double two_pi = 2 * std::numbers::pi;
    if (a <= std::numbers::pi && a > -std::numbers::pi) return a;  // already: two compares, no arithmetic
    if (!(a == a) || a > 1e15 || a < -1e15) return 0;  // NaN or absurd
    const double turns = a * (1 / two_pi);  // a multiplication: the loops below correct a turn off by one
    a -= static_cast<double>(static_cast<std::int64_t>(turns < 0 ? turns - 0.5 : turns + 0.5)) * two_pi;
    while (a > std::numbers::pi) a -= two_pi;
    while (a <= -std::numbers::pi) a += two_pi;
    return a;
}

inline constexpr double deg = std::numbers::pi / 180.0;

// The unit conversions multiply by these: a double divide is a 560-instruction
// library call on a core without a double-precision FPU (a Cortex-M4F), a
// multiply 34, and the results differ from a division's by 1 ulp at most.
inline constexpr double per_thousand = 1e-3;  // mm -> m
inline constexpr double per_ten = 0.1;        // decivolts -> V, ...

}  // namespace detail

/// Reads a SIP into `s`. With any status but ok, `s` is not touched.
[[nodiscard]] constexpr sip_status decode_sip(packet_view p, const robot_params& params, robot_state& s) noexcept {
    if (!is_sip_type(p.type())) return sip_status::not_a_sip;
    packet_reader r{p.data()};
    constexpr std::size_t fixed = 2 + 2 + 2 + 2 + 2 + 1 + 2 + 2 + 2 + 1 + 1;
    if (!r.has(fixed)) return sip_status::too_short;
    {
        // The sonar count is the last fixed byte; the readings must all be there.
        const std::size_t count = p.data()[fixed - 1];
        if (!r.has(fixed + 3 * count)) return sip_status::too_short;
    }

    // Nothing below fails: s is rewritten in place (no copy of its 32
    // readings), each field set from this SIP or back to its default (the
    // test "every field is rewritten" checks each field of robot_state).
    robot_state& n = s;
    for (auto& sr : n.sonar) sr.fresh = false;
    n.type = p.type();
    n.rot_vel_reported = false;
    n.battery_x10 = false;
    n.sonar_ignored = 0;
    n.tail_fields = 0;
    n.grip_state = 0;
    n.paddles = paddle_state::none;
    n.lift = lift_state::none;
    n.anport = 0;
    n.analog = 0;
    n.digin = 0;
    n.digout = 0;
    n.charge = arcos::charge_state::unknown;
    n.charge_raw = -1;
    n.fault_flags = 0;
    n.lat_vel = 0;
    n.temperature = 0;
    n.state_of_charge = 0;
    n.uc_time = 0;
    n.flags3 = 0;
    const double metres_per_unit = params.dist_conv * detail::per_thousand;
    const double metres_per_s_per_unit = params.vel_conv * detail::per_thousand;
    const double metres_per_range_unit = params.range_conv * detail::per_thousand;

    n.xpos = static_cast<std::uint16_t>(r.u16() & 0x7FFF);
    n.ypos = static_cast<std::uint16_t>(r.u16() & 0x7FFF);
    n.thpos = r.i16();
    n.x = n.xpos * metres_per_unit;
    n.y = n.ypos * metres_per_unit;
    n.th = detail::normalize_angle(n.thpos * params.angle_conv);

    const std::int16_t lvel = r.i16();
    const std::int16_t rvel = r.i16();
    n.left_vel = lvel * metres_per_s_per_unit;
    n.right_vel = rvel * metres_per_s_per_unit;
    n.vel = (n.left_vel + n.right_vel) * 0.5;
    // ARIA: rotation = (R - L) / 2 x DiffConvFactor, wheel speeds in mm/s.
    n.rot_vel = (static_cast<double>(rvel) - lvel) * params.vel_conv * 0.5 * params.diff_conv;

    n.battery = r.u8() * detail::per_ten;

    n.stall_bumpers = r.u16();
    n.left_stall = n.stall_bumpers & 0x0001;
    n.rear_bumpers = static_cast<std::uint8_t>((n.stall_bumpers >> 1) & 0x7F);
    n.right_stall = n.stall_bumpers & 0x0100;
    n.front_bumpers = static_cast<std::uint8_t>((n.stall_bumpers >> 9) & 0x7F);

    n.control_raw = r.i16();
    n.control = detail::normalize_angle(n.control_raw * params.angle_conv);

    n.flags = r.u16();
    n.motors_enabled = n.flags & 0x0001;
    n.sonar_arrays = static_cast<std::uint8_t>((n.flags >> 1) & 0x0F);
    n.sonar_on = n.sonar_arrays != 0;
    n.estop = n.flags & 0x0020;
    n.charger_power_good = n.flags & 0x0400;

    n.compass_raw = r.u8();
    n.has_compass = n.compass_raw >= 1 && n.compass_raw <= 180;
    n.compass = n.has_compass ? n.compass_raw * 2 * detail::deg : 0.0;

    n.sonar_count = r.u8();
    for (std::size_t i = 0; i != n.sonar_count; ++i) {
        const std::uint8_t number = r.u8();
        const std::uint16_t range = r.u16();
        if (number >= max_sonar) {
            ++n.sonar_ignored;
            continue;
        }
        n.sonar[number] = {range * metres_per_range_unit, true, true, range};
    }

    // The optional tail, one field at a time while it fits.
    const auto next = [&](sip_tail f) {
        const std::size_t i = static_cast<std::size_t>(f);
        if (n.tail_fields != i || !r.has(sip_tail_sizes[i])) return false;
        ++n.tail_fields;
        return true;
    };
    if (next(sip_tail::grip_state)) {
        n.grip_state = r.u8();
        n.paddles = paddles_of(n.grip_state);
        n.lift = lift_of(n.grip_state);
    }
    if (next(sip_tail::anport)) n.anport = r.u8();
    if (next(sip_tail::analog)) n.analog = r.u8();
    if (next(sip_tail::digin)) n.digin = r.u8();
    if (next(sip_tail::digout)) n.digout = r.u8();
    if (next(sip_tail::battery_x10)) {
        n.battery = r.u16() * detail::per_ten;
        n.battery_x10 = true;
    }
    if (next(sip_tail::charge_state)) {
        n.charge_raw = r.i8();
        n.charge = n.charge_raw >= -1 && n.charge_raw <= 4 ? static_cast<arcos::charge_state>(n.charge_raw)
                                                           : arcos::charge_state::unknown;
    }
    if (next(sip_tail::rot_vel)) {
        n.rot_vel = r.i16() * detail::per_ten * detail::deg;
        n.rot_vel_reported = true;
    }
    if (next(sip_tail::fault_flags)) n.fault_flags = r.u16();
    if (next(sip_tail::lat_vel)) n.lat_vel = r.i16() * detail::per_thousand;
    if (next(sip_tail::temperature)) n.temperature = r.i8();
    if (next(sip_tail::state_of_charge)) n.state_of_charge = r.u8();
    if (next(sip_tail::uc_time)) n.uc_time = r.u32();
    if (next(sip_tail::flags3)) n.flags3 = r.u32();

    return sip_status::ok;
}

}  // namespace borg::body::arcos
