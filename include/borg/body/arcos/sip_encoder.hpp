// borg/body/arcos/sip_encoder.hpp - the standard SIP a simulated robot sends.
//
//   namespace arcos = borg::body::arcos;
//   arcos::robot_report r;
//   arcos::set_motion(r, 0.3, -0.35, arcos::p3dx_sh);        // m/s, rad/s -> wheel speeds
//   auto sip = arcos::encode_sip(r, arcos::p3dx_sh, readings);
//   send(sip.pkt.wire());  readings = readings.subspan(sip.sonar_sent);  // the rest next cycle
//
// The inverse of decode_sip(), in the same units and with the same factors
// (those of the subclass the server names in its SYNC2 reply):
// - type 0x33 when a wheel turns or the robot rotates, else 0x32;
// - XPOS, YPOS: the pose in DistConvFactor units, as 15-bit counters that
//   wrap at 0x8000, so an unbounded pose needs no state here;
// - THPOS: the heading in units of a 4096th of a turn (for AngleConvFactor
//   2 pi / 4096), in -2048..2047;
// - L VEL, R VEL: the wheel speeds; ROTVEL: the rotational speed (both are
//   sent, as ARCOS does, so set them consistently: set_motion());
// - the sonar readings the caller passes, as many as keep the packet's
//   count N within the limit (200); sonar_sent says how many went in, so
//   the caller sends the others in the next SIPs;
// - the optional tail as far as the layout says: P2OS stops after DIGOUT,
//   ARCOS after FAULTFLAGS, AMRISim after STATE OF CHARGE (the default).
// Values are rounded to the nearest unit and clamped to their field.
#pragma once

#include <cstddef>
#include <cstdint>
#include <numbers>
#include <span>

#include "borg/body/arcos/packet.hpp"
#include "borg/body/arcos/robot_params.hpp"
#include "borg/body/arcos/sip.hpp"

namespace borg::body::arcos {

/// How many of the optional fields a SIP carries.
enum class sip_layout : std::uint8_t {
    p2os = 5,      // through DIGOUT
    arcos = 9,     // through FAULTFLAGS
    amrisim = 12,  // through STATE OF CHARGE
    full = 14,     // through FLAGS3
};

/// One sonar reading to send.
struct sonar_out {
    std::uint8_t number = 0;
    double range = 0;  // m
};

/// What a simulated robot reports, in SI units.
struct robot_report {
    double x = 0, y = 0;        // m, odometry (any size: the counters wrap)
    double th = 0;              // rad, odometry heading (any angle)
    double left_vel = 0;        // m/s
    double right_vel = 0;       // m/s
    double rot_vel = 0;         // rad/s, counter-clockwise positive
    double battery = 13.0;      // V
    bool left_stall = false;
    bool right_stall = false;
    std::uint8_t front_bumpers = 0;  // bit i: front bumper i touches (7 bits)
    std::uint8_t rear_bumpers = 0;
    double control = 0;         // rad; AMRISim sends 0
    bool motors_enabled = false;
    std::uint8_t sonar_arrays = 0;   // bits 0-3: arrays on (FLAGS bits 1-4)
    bool estop = false;              // FLAGS bit 5
    std::uint16_t other_flags = 0;   // ORed into FLAGS as they are
    std::uint8_t compass = 0;        // 2-degree units, 0 none
    std::uint8_t grip_state = 0;
    std::uint8_t anport = 0;
    std::uint8_t analog = 0;
    std::uint8_t digin = 0xFF;
    std::uint8_t digout = 0xFF;
    arcos::charge_state charge = arcos::charge_state::not_charging;
    std::uint16_t fault_flags = 0;
    double lat_vel = 0;              // m/s
    std::int8_t temperature = -127;  // deg C, -127 none
    std::uint8_t state_of_charge = 0;// %, 0 none
    std::uint32_t uc_time = 0;       // us
    std::uint32_t flags3 = 0;
};

/// Sets the wheel speeds and the rotational speed of a report from a
/// translational speed v (m/s) and a rotational speed w (rad/s), by
/// DiffConvFactor: right = v + w / DiffConv, left = v - w / DiffConv (mm/s).
constexpr void set_motion(robot_report& r, double v, double w, const robot_params& p) noexcept {
    const double spread_mm = p.diff_conv > 0 ? w / p.diff_conv : 0.0;
    r.left_vel = v - spread_mm / 1000.0;
    r.right_vel = v + spread_mm / 1000.0;
    r.rot_vel = w;
}

/// The data bytes of a SIP without sonar readings.
[[nodiscard]] constexpr std::size_t sip_fixed_size(sip_layout layout) noexcept {
    std::size_t n = 19;
    for (std::size_t i = 0; i != static_cast<std::size_t>(layout) && i != sip_tail_count; ++i) n += sip_tail_sizes[i];
    return n;
}
/// How many sonar readings fit in one SIP within a count limit.
[[nodiscard]] constexpr std::size_t max_sonar_per_sip(sip_layout layout = sip_layout::amrisim,
                                                      std::size_t limit = safe_count) noexcept {
    const std::size_t used = 1 + sip_fixed_size(layout) + 2;  // type, data, checksum
    const std::size_t room = limit > max_count ? max_count : limit;
    const std::size_t n = room > used ? (room - used) / 3 : 0;
    return n > 255 ? 255 : n;
}

struct encoded_sip {
    packet pkt;
    std::size_t sonar_sent = 0;  // readings taken from the front of the list given
};

namespace detail {

/// Rounded to the nearest integer (halves away from zero), clamped to lo..hi; NaN gives 0.
[[nodiscard]] constexpr std::int64_t round_clamp(double v, std::int64_t lo, std::int64_t hi) noexcept {
    if (!(v == v)) return 0 < lo ? lo : (0 > hi ? hi : 0);
    if (v <= static_cast<double>(lo)) return lo;
    if (v >= static_cast<double>(hi)) return hi;
    return static_cast<std::int64_t>(v < 0 ? v - 0.5 : v + 0.5);
}
/// A wrapping counter: v rounded, modulo `range` (a power of two), as 0..range-1.
[[nodiscard]] constexpr std::uint32_t wrap_counter(double v, std::uint32_t range) noexcept {
    constexpr double limit = 4.5e15;  // beyond it doubles have no units left
    const std::int64_t u = round_clamp(v, -static_cast<std::int64_t>(limit), static_cast<std::int64_t>(limit));
    return static_cast<std::uint32_t>(static_cast<std::uint64_t>(u) & (range - 1));
}

}  // namespace detail

/// The heading counter for an angle: 4096 units per turn, in -2048..2047.
[[nodiscard]] constexpr std::int16_t thpos_of(double th) noexcept {
    const std::uint32_t u = detail::wrap_counter(th * (4096.0 / (2 * std::numbers::pi)), 4096);
    return static_cast<std::int16_t>(u >= 2048 ? static_cast<std::int32_t>(u) - 4096 : static_cast<std::int32_t>(u));
}

/// A standard SIP for a report, with the first readings of `sonar` that fit
/// (an empty packet if `limit` leaves no room for the fixed fields).
[[nodiscard]] constexpr encoded_sip encode_sip(const robot_report& r, const robot_params& p,
                                               std::span<const sonar_out> sonar = {},
                                               sip_layout layout = sip_layout::amrisim,
                                               std::size_t limit = safe_count) noexcept {
    using detail::round_clamp;
    const auto i16 = [](double v) { return static_cast<std::int16_t>(round_clamp(v, -32768, 32767)); };
    const auto u16 = [](double v) { return static_cast<std::uint16_t>(round_clamp(v, 0, 65535)); };

    const std::int16_t lvel = i16(r.left_vel * 1000.0 / p.vel_conv);
    const std::int16_t rvel = i16(r.right_vel * 1000.0 / p.vel_conv);
    const std::int16_t rotvel = i16(r.rot_vel / detail::deg * 10.0);
    const bool moving = lvel != 0 || rvel != 0 || rotvel != 0;

    std::size_t n = max_sonar_per_sip(layout, limit);
    if (sonar.size() < n) n = sonar.size();

    packet_writer w{static_cast<std::uint8_t>(moving ? 0x33 : 0x32), limit};
    w.u16(static_cast<std::uint16_t>(detail::wrap_counter(r.x * 1000.0 / p.dist_conv, 0x8000)));
    w.u16(static_cast<std::uint16_t>(detail::wrap_counter(r.y * 1000.0 / p.dist_conv, 0x8000)));
    w.i16(thpos_of(r.th));
    w.i16(lvel).i16(rvel);
    w.u8(static_cast<std::uint8_t>(round_clamp(r.battery * 10.0, 0, 255)));
    w.u16(static_cast<std::uint16_t>((r.left_stall ? 0x0001 : 0) | ((r.rear_bumpers & 0x7F) << 1) |
                                     (r.right_stall ? 0x0100 : 0) | ((r.front_bumpers & 0x7F) << 9)));
    w.i16(p.angle_conv > 0 ? i16(detail::normalize_angle(r.control) / p.angle_conv) : std::int16_t{0});
    w.u16(static_cast<std::uint16_t>(r.other_flags | (r.motors_enabled ? 0x0001 : 0) |
                                     ((r.sonar_arrays & 0x0F) << 1) | (r.estop ? 0x0020 : 0)));
    w.u8(r.compass);
    w.u8(static_cast<std::uint8_t>(n));
    for (std::size_t i = 0; i != n; ++i) {
        w.u8(sonar[i].number);
        w.u16(u16(sonar[i].range * 1000.0 / p.range_conv));
    }
    const std::size_t tail = static_cast<std::size_t>(layout);
    const auto want = [tail](sip_tail f) { return static_cast<std::size_t>(f) < tail; };
    if (want(sip_tail::grip_state)) w.u8(r.grip_state);
    if (want(sip_tail::anport)) w.u8(r.anport);
    if (want(sip_tail::analog)) w.u8(r.analog);
    if (want(sip_tail::digin)) w.u8(r.digin);
    if (want(sip_tail::digout)) w.u8(r.digout);
    if (want(sip_tail::battery_x10)) w.u16(u16(r.battery * 10.0));
    if (want(sip_tail::charge_state)) w.i8(static_cast<std::int8_t>(r.charge));
    if (want(sip_tail::rot_vel)) w.i16(rotvel);
    if (want(sip_tail::fault_flags)) w.u16(r.fault_flags);
    if (want(sip_tail::lat_vel)) w.i16(i16(r.lat_vel * 1000.0));
    if (want(sip_tail::temperature)) w.i8(r.temperature);
    if (want(sip_tail::state_of_charge)) w.u8(r.state_of_charge);
    if (want(sip_tail::uc_time)) w.u32(r.uc_time);
    if (want(sip_tail::flags3)) w.u32(r.flags3);

    const auto done = w.finish();
    if (!done) return {};  // a limit too small for the fixed fields
    return {*done, n};
}

}  // namespace borg::body::arcos
