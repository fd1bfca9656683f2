// borg/body/arcos/sim_stat.hpp - SIMSTAT (packet type 0x62): a simulator's
// own status and the robot's true pose, the answer to SIM_STAT (237).
//
//   namespace arcos = borg::body::arcos;
//   transport.write(arcos::command_packet(arcos::command::sim_stat, 2).wire());  // one before every SIP
//   arcos::sim_stat s;
//   const auto r = arcos::decode_sim_stat(p, s);       // client, with a received packet p
//   if (r) compare(s.true_pose(), odometry);           // m, m, rad in the simulator's world frame
//   else log("SIMSTAT refused: %s at data byte %zu", to_string(r.status).data(), r.at);
//   auto pkt = arcos::encode_sim_stat(s);              // server
//
// SIM_STAT's argument: 1 asks for one SIMSTAT, 2 for one before every SIP,
// 0 stops them; simulators (MobileSim, AMRISim, pioneer-sim) answer it,
// robots ignore it. Send the integer: the manuals say a bare SIM_STAT asks
// for one, and pioneer-sim sends one, but AMRISim reads it as 0.
//
// The packet's data, as AMRISim writes it (offsets after the type byte;
// little-endian; 56 bytes, N = 59):
//    0  two reserved bytes, 0 (empty strings in older simulators' packets)
//    2  u32 flags: bit 1 the map is georeferenced (the GPS block is valid),
//       bit 2 the odometry error block is valid (AMRISim sets it when its
//       robot model simulates odometry error; bit 0, "have a map" in
//       AMRISim's manual, is never set by AMRISim)
//    6  u16 ms: simulated time of one loop, real time one loop should
//       take, real time the last loop took
//   12  i32 true x mm, true y mm, true z mm, true th (whole degrees)
//   28  the GPS block, i32 each: latitude and longitude in degrees
//       x 10e6 (= 10^7, as AMRISim writes them), altitude cm, GPS quality
//       (normally 100, 0 in a bad-GPS sector, -1 without a simulated GPS;
//       AMRISim writes it as 4 bytes although its manual says a byte)
//   44  the odometry error block, i32 each: x, y (mm) and th (deg), each
//       x 10e6 (= 10^7)
// New fields may follow in later simulators.
//
// decode_sim_stat() is bounds-checked and refuses, saying what and at which
// data byte: another packet type, data shorter than the 28 bytes up to the
// true theta, reserved bytes that are not 0 (an older layout), a block
// that stops part way, and flags that promise a block the packet lacks. A
// packet that stops after the pose or after the GPS block is taken, with
// has_gps / has_odometry_error false for what is missing. With any status
// but ok, the sim_stat is not touched.
//
// No allocation, no exceptions.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <numbers>
#include <string_view>

#include "borg/body/arcos/odometry.hpp"
#include "borg/body/arcos/packet.hpp"

namespace borg::body::arcos {

inline constexpr std::uint8_t sim_stat_packet_type = 0x62;

namespace sim_stat_flag {
inline constexpr std::uint32_t georeferenced = 1u << 1;    // the GPS block holds a position
inline constexpr std::uint32_t odometry_error = 1u << 2;   // the odometry error block holds data
}  // namespace sim_stat_flag

/// The fields of a SIMSTAT packet, as sent (see the layout above).
struct sim_stat {
    std::uint32_t flags = 0;
    std::uint16_t sim_interval_ms = 0;   // simulated time of one loop
    std::uint16_t real_interval_ms = 0;  // real time one loop should take
    std::uint16_t last_interval_ms = 0;  // real time the last loop took
    std::int32_t x_mm = 0;               // true pose in the simulator's world frame
    std::int32_t y_mm = 0;
    std::int32_t z_mm = 0;
    std::int32_t th_deg = 0;
    bool has_gps = false;                // the GPS block was there
    std::int32_t latitude = 0;           // degrees x 10e6
    std::int32_t longitude = 0;          // degrees x 10e6
    std::int32_t altitude_cm = 0;
    std::int32_t gps_quality = -1;       // 100 good, 0 bad sector, -1 no GPS
    bool has_odometry_error = false;     // the odometry error block was there
    std::int32_t odometry_error_x = 0;   // mm x 10e6
    std::int32_t odometry_error_y = 0;   // mm x 10e6
    std::int32_t odometry_error_th = 0;  // deg x 10e6

    /// The true pose in SI units: m, m, rad in (-pi, pi].
    [[nodiscard]] pose true_pose() const noexcept {
        double th = std::remainder(static_cast<double>(th_deg), 360.0);
        if (th == -180.0) th = 180.0;
        return {x_mm / 1000.0, y_mm / 1000.0, th * std::numbers::pi / 180.0};
    }
    [[nodiscard]] constexpr bool georeferenced() const noexcept { return (flags & sim_stat_flag::georeferenced) != 0; }
};

/// Why decode_sim_stat() refused a packet.
enum class sim_stat_status : std::uint8_t {
    ok,
    not_sim_stat,               // the packet type is not 0x62
    too_short,                  // the data stops before the end of the true theta (28 bytes)
    reserved_not_zero,          // one of the first two bytes is not 0: not this layout
    gps_block_truncated,        // the GPS block (16 bytes at 28) stops part way
    odometry_block_truncated,   // the odometry error block (12 bytes at 44) stops part way
    gps_block_missing,          // flags bit 1 set, but the data ends before the GPS block
    odometry_block_missing,     // flags bit 2 set, but the data ends before the odometry error block
};

[[nodiscard]] constexpr std::string_view to_string(sim_stat_status s) noexcept {
    switch (s) {
        case sim_stat_status::ok: return "ok";
        case sim_stat_status::not_sim_stat: return "not a SIMSTAT packet (type is not 0x62)";
        case sim_stat_status::too_short: return "too short: the fields up to the true theta need 28 data bytes";
        case sim_stat_status::reserved_not_zero: return "a reserved byte is not 0 (not the SIMSTAT layout this reads)";
        case sim_stat_status::gps_block_truncated: return "the GPS block (16 bytes from data byte 28) stops part way";
        case sim_stat_status::odometry_block_truncated:
            return "the odometry error block (12 bytes from data byte 44) stops part way";
        case sim_stat_status::gps_block_missing: return "the flags say georeferenced, but there is no GPS block";
        case sim_stat_status::odometry_block_missing:
            return "the flags say odometry error data, but there is no odometry error block";
    }
    return "?";
}

/// What decode_sim_stat() said: the status and the data byte it concerns
/// (0 for ok and not_sim_stat).
struct sim_stat_result {
    sim_stat_status status = sim_stat_status::ok;
    std::size_t at = 0;
    [[nodiscard]] constexpr explicit operator bool() const noexcept { return status == sim_stat_status::ok; }
};

namespace detail {
inline constexpr std::size_t sim_stat_pose_end = 28;
inline constexpr std::size_t sim_stat_gps_size = 16;
inline constexpr std::size_t sim_stat_odometry_size = 12;
}  // namespace detail

/// Reads a SIMSTAT packet into `s` (untouched unless the result is ok).
[[nodiscard]] constexpr sim_stat_result decode_sim_stat(packet_view p, sim_stat& s) noexcept {
    using detail::sim_stat_gps_size;
    using detail::sim_stat_odometry_size;
    using detail::sim_stat_pose_end;
    if (p.type() != sim_stat_packet_type) return {sim_stat_status::not_sim_stat, 0};
    const byte_span d = p.data();
    if (d.size() < sim_stat_pose_end) return {sim_stat_status::too_short, d.size()};
    if (d[0] != 0) return {sim_stat_status::reserved_not_zero, 0};
    if (d[1] != 0) return {sim_stat_status::reserved_not_zero, 1};

    packet_reader r{d};
    r.skip(2);
    sim_stat n;
    n.flags = r.u32();
    n.sim_interval_ms = r.u16();
    n.real_interval_ms = r.u16();
    n.last_interval_ms = r.u16();
    n.x_mm = r.i32();
    n.y_mm = r.i32();
    n.z_mm = r.i32();
    n.th_deg = r.i32();

    if (r.has(sim_stat_gps_size)) {
        n.has_gps = true;
        n.latitude = r.i32();
        n.longitude = r.i32();
        n.altitude_cm = r.i32();
        n.gps_quality = r.i32();
    } else if (!r.empty()) {
        return {sim_stat_status::gps_block_truncated, d.size()};
    }
    if (n.has_gps && r.has(sim_stat_odometry_size)) {
        n.has_odometry_error = true;
        n.odometry_error_x = r.i32();
        n.odometry_error_y = r.i32();
        n.odometry_error_th = r.i32();
    } else if (n.has_gps && !r.empty()) {
        return {sim_stat_status::odometry_block_truncated, d.size()};
    }
    // Bytes after the odometry error block are later fields: not read.

    if ((n.flags & sim_stat_flag::georeferenced) && !n.has_gps) {
        return {sim_stat_status::gps_block_missing, sim_stat_pose_end};
    }
    if ((n.flags & sim_stat_flag::odometry_error) && !n.has_odometry_error) {
        return {sim_stat_status::odometry_block_missing, d.size()};
    }
    if (r.overrun()) return {sim_stat_status::too_short, d.size()};  // cannot happen: every read was checked
    s = n;
    return {};
}

/// The SIMSTAT packet for `s`, every block written (as AMRISim sends it,
/// N = 59); has_gps and has_odometry_error are not looked at.
[[nodiscard]] constexpr packet encode_sim_stat(const sim_stat& s) noexcept {
    return *packet_writer{sim_stat_packet_type}
                .u8(0)
                .u8(0)
                .u32(s.flags)
                .u16(s.sim_interval_ms)
                .u16(s.real_interval_ms)
                .u16(s.last_interval_ms)
                .i32(s.x_mm)
                .i32(s.y_mm)
                .i32(s.z_mm)
                .i32(s.th_deg)
                .i32(s.latitude)
                .i32(s.longitude)
                .i32(s.altitude_cm)
                .i32(s.gps_quality)
                .i32(s.odometry_error_x)
                .i32(s.odometry_error_y)
                .i32(s.odometry_error_th)
                .finish();
}

}  // namespace borg::body::arcos
