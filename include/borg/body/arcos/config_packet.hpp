// borg/body/arcos/config_packet.hpp - the CONFIG packet (type 0x20), the reply to CONFIG.
//
//   borg::body::arcos::robot_config c;            // p3dx-sh-like defaults
//   c.name = "borg";
//   auto p = borg::body::arcos::encode_config(c);  // server
//   auto got = borg::body::arcos::parse_config(v); // client
//
// The robot's FLASH settings and their current values, in ARIA's reading
// order (ArRobotConfigPacketReader): strings are NUL-terminated, the rest
// little-endian. ARIA takes its absolute speed and acceleration limits from
// the "top" fields and its working limits from the current ones, so a
// server must not leave them 0: the robot would refuse to move. The
// defaults below are this library's simulated p3dx-sh: tops of 2200 mm/s
// and 500 deg/s (ARIA's p3dx-sh maxima), accel tops of 9999 (as AMRISim
// sends), and working values like AMRISim's P3-DX model (1000 mm/s,
// 100 deg/s, 300/600 mm/s^2, 100 deg/s^2). Units: mm, mm/s, deg/s, ms,
// decivolts.
//
// encode_config() writes every field through the charge threshold (as
// AMRISim does; N is 123 with the default strings). parse_config() reads
// what is there: the fields up to the current trans KI are required, later
// ones are read while bytes remain; its string fields are views into the
// packet. config_sip_cycle() reads the required fields only, for the SIP
// cycle (what a client keeps of the packet when it reads it).
#pragma once

#include <cstdint>
#include <optional>
#include <string_view>

#include "borg/body/arcos/packet.hpp"

namespace borg::body::arcos {

inline constexpr std::uint8_t config_packet_type = 0x20;

struct robot_config {
    std::string_view robot_class = "Pioneer";
    std::string_view subclass = "p3dx-sh";
    std::string_view serial = "borg";
    std::uint8_t at_p2os = 0;            // 1 on an AT with P2OS
    std::uint16_t rot_vel_top = 500;     // deg/s
    std::uint16_t trans_vel_top = 2200;  // mm/s
    std::uint16_t rot_acc_top = 9999;    // deg/s^2
    std::uint16_t trans_acc_top = 9999;  // mm/s^2
    std::uint16_t pwm_max = 400;
    std::string_view name = "borg";
    std::uint8_t sip_cycle = 100;        // ms
    std::uint8_t host_baud = 0;          // 0 9600 ... 4 115200
    std::uint8_t aux1_baud = 0;
    std::uint16_t has_gripper = 0;
    std::uint16_t front_sonar = 1;
    std::uint8_t rear_sonar = 1;         // a byte, not a uint
    std::uint16_t low_battery = 0;       // decivolts
    std::uint16_t rev_count = 0;
    std::uint16_t watchdog = 2000;       // ms
    std::uint8_t normal_mpacs = 0;
    std::uint16_t stall_val = 0;
    std::uint16_t stall_count = 0;
    std::uint16_t joy_vel = 0;
    std::uint16_t joy_rot_vel = 0;
    std::uint16_t rot_vel_max = 100;     // deg/s, current
    std::uint16_t trans_vel_max = 1000;  // mm/s, current
    std::uint16_t rot_accel = 100;       // deg/s^2
    std::uint16_t rot_decel = 100;
    std::uint16_t rot_kp = 0;
    std::uint16_t rot_kv = 0;
    std::uint16_t rot_ki = 0;
    std::uint16_t trans_accel = 300;     // mm/s^2
    std::uint16_t trans_decel = 600;
    std::uint16_t trans_kp = 0;
    std::uint16_t trans_kv = 0;
    std::uint16_t trans_ki = 0;
    std::uint8_t front_bumps = 5;
    std::uint8_t rear_bumps = 5;
    std::uint8_t charger = 0;
    std::uint8_t sonar_cycle = 0;        // ms
    std::uint8_t autobaud = 2;           // 2: set
    std::uint8_t gyro_type = 0;          // 1: has a gyro
    std::int16_t drift_factor = 0;
    std::uint8_t aux2_baud = 0;
    std::uint8_t aux3_baud = 0;
    std::uint16_t ticks_mm = 0;
    std::uint16_t shutdown_voltage = 0;  // decivolts
    std::string_view firmware_version = "borg";
    std::uint16_t gyro_cw = 0;
    std::uint16_t gyro_ccw = 0;
    std::uint8_t kinematics_delay = 0;
    std::uint16_t lat_vel_top = 0;
    std::uint16_t lat_acc_top = 0;
    std::uint16_t lat_vel_max = 0;
    std::uint16_t lat_accel = 0;
    std::uint16_t lat_decel = 0;
    std::uint16_t charge_threshold = 0;

    /// How many fields after the required ones the packet had (parse only).
    std::uint8_t optional_fields = 0;
};

/// The CONFIG packet for a configuration; nothing if its strings hold a NUL
/// or are too long for N = 200.
[[nodiscard]] constexpr std::optional<packet> encode_config(const robot_config& c) noexcept {
    packet_writer w{config_packet_type};
    w.cstring(c.robot_class).cstring(c.subclass).cstring(c.serial).u8(c.at_p2os);
    w.u16(c.rot_vel_top).u16(c.trans_vel_top).u16(c.rot_acc_top).u16(c.trans_acc_top).u16(c.pwm_max);
    w.cstring(c.name).u8(c.sip_cycle).u8(c.host_baud).u8(c.aux1_baud);
    w.u16(c.has_gripper).u16(c.front_sonar).u8(c.rear_sonar).u16(c.low_battery).u16(c.rev_count);
    w.u16(c.watchdog).u8(c.normal_mpacs).u16(c.stall_val).u16(c.stall_count).u16(c.joy_vel).u16(c.joy_rot_vel);
    w.u16(c.rot_vel_max).u16(c.trans_vel_max).u16(c.rot_accel).u16(c.rot_decel);
    w.u16(c.rot_kp).u16(c.rot_kv).u16(c.rot_ki);
    w.u16(c.trans_accel).u16(c.trans_decel).u16(c.trans_kp).u16(c.trans_kv).u16(c.trans_ki);
    w.u8(c.front_bumps).u8(c.rear_bumps).u8(c.charger).u8(c.sonar_cycle).u8(c.autobaud).u8(c.gyro_type);
    w.i16(c.drift_factor).u8(c.aux2_baud).u8(c.aux3_baud).u16(c.ticks_mm).u16(c.shutdown_voltage);
    w.cstring(c.firmware_version).u16(c.gyro_cw).u16(c.gyro_ccw).u8(c.kinematics_delay);
    w.u16(c.lat_vel_top).u16(c.lat_acc_top).u16(c.lat_vel_max).u16(c.lat_accel).u16(c.lat_decel);
    w.u16(c.charge_threshold);
    return w.finish();
}

namespace detail {
/// The required fields, through the current trans KI, from r into c;
/// false if the packet ends before them.
inline bool read_config_required(packet_reader& r, robot_config& c) noexcept {
    c.robot_class = r.cstring();
    c.subclass = r.cstring();
    c.serial = r.cstring();
    c.at_p2os = r.u8();
    c.rot_vel_top = r.u16();
    c.trans_vel_top = r.u16();
    c.rot_acc_top = r.u16();
    c.trans_acc_top = r.u16();
    c.pwm_max = r.u16();
    c.name = r.cstring();
    c.sip_cycle = r.u8();
    c.host_baud = r.u8();
    c.aux1_baud = r.u8();
    c.has_gripper = r.u16();
    c.front_sonar = r.u16();
    c.rear_sonar = r.u8();
    c.low_battery = r.u16();
    c.rev_count = r.u16();
    c.watchdog = r.u16();
    c.normal_mpacs = r.u8();
    c.stall_val = r.u16();
    c.stall_count = r.u16();
    c.joy_vel = r.u16();
    c.joy_rot_vel = r.u16();
    c.rot_vel_max = r.u16();
    c.trans_vel_max = r.u16();
    c.rot_accel = r.u16();
    c.rot_decel = r.u16();
    c.rot_kp = r.u16();
    c.rot_kv = r.u16();
    c.rot_ki = r.u16();
    c.trans_accel = r.u16();
    c.trans_decel = r.u16();
    c.trans_kp = r.u16();
    c.trans_kv = r.u16();
    c.trans_ki = r.u16();
    return !r.overrun();
}
}  // namespace detail

/// The SIP cycle (ms) of a CONFIG packet, read as parse_config() reads it;
/// nothing where parse_config() gives nothing. It reads only the required
/// fields (a client that needs no more keeps no parser of the rest).
[[nodiscard]] inline std::optional<std::uint8_t> config_sip_cycle(packet_view p) noexcept {
    if (p.type() != config_packet_type) return std::nullopt;
    packet_reader r{p};
    robot_config c;
    if (!detail::read_config_required(r, c)) return std::nullopt;
    return c.sip_cycle;
}

/// Reads a CONFIG packet; nothing if it is not type 0x20 or ends before
/// the current trans KI.
[[nodiscard]] inline std::optional<robot_config> parse_config(packet_view p) noexcept {
    if (p.type() != config_packet_type) return std::nullopt;
    packet_reader r{p};
    robot_config c;
    if (!detail::read_config_required(r, c)) return std::nullopt;

    // The rest only while it is there; the first field that does not fit
    // ends it. A field not sent reads as 0 (or empty), not as a default.
    c.front_bumps = c.rear_bumps = c.charger = c.sonar_cycle = c.autobaud = c.gyro_type = 0;
    c.drift_factor = 0;
    c.aux2_baud = c.aux3_baud = 0;
    c.ticks_mm = c.shutdown_voltage = 0;
    c.firmware_version = {};
    c.gyro_cw = c.gyro_ccw = 0;
    c.kinematics_delay = 0;
    c.lat_vel_top = c.lat_acc_top = c.lat_vel_max = c.lat_accel = c.lat_decel = c.charge_threshold = 0;
    std::uint8_t got = 0;
    bool go = true;
    const auto u8 = [&](std::uint8_t& f) {
        if (go && r.has(1)) {
            f = r.u8();
            ++got;
        } else {
            go = false;
        }
    };
    const auto u16 = [&](std::uint16_t& f) {
        if (go && r.has(2)) {
            f = r.u16();
            ++got;
        } else {
            go = false;
        }
    };
    const auto i16 = [&](std::int16_t& f) {
        if (go && r.has(2)) {
            f = r.i16();
            ++got;
        } else {
            go = false;
        }
    };
    const auto str = [&](std::string_view& f) {
        if (go && !r.empty()) {
            f = r.cstring();
            ++got;
        } else {
            go = false;
        }
    };
    u8(c.front_bumps);
    u8(c.rear_bumps);
    u8(c.charger);
    u8(c.sonar_cycle);
    u8(c.autobaud);
    u8(c.gyro_type);
    i16(c.drift_factor);
    u8(c.aux2_baud);
    u8(c.aux3_baud);
    u16(c.ticks_mm);
    u16(c.shutdown_voltage);
    str(c.firmware_version);
    u16(c.gyro_cw);
    u16(c.gyro_ccw);
    u8(c.kinematics_delay);
    u16(c.lat_vel_top);
    u16(c.lat_acc_top);
    u16(c.lat_vel_max);
    u16(c.lat_accel);
    u16(c.lat_decel);
    u16(c.charge_threshold);
    c.optional_fields = got;
    return c;
}

}  // namespace borg::body::arcos
