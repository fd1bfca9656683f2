// borg/body/arcos/commands.hpp - client commands: their numbers, building them, reading them.
//
//   namespace arcos = borg::body::arcos;
//   transport.write(arcos::cmd::vel(250).wire());          // client side
//   const arcos::client_command c = arcos::parse_command(p);  // server side
//   if (c.command() == arcos::command::vel && c.has_int) set_speed(c.value);
//
// A client command is a packet whose type byte is the command number. Its
// argument, if any, is one of
// - nothing;
// - an integer: 0x3B and the value, or 0x1B and the magnitude of a negative
//   value, 2 bytes little-endian;
// - a string: 0x2B, a length byte, the characters.
// Client command arguments are plain mm, mm/s, degrees, deg/s; the robot's
// conversion factors do not apply to them.
//
// Building (namespace cmd): one function per command, returning the packet.
// Integer arguments are clamped to -32768..32767, the range ARIA sends.
// OPEN, CLOSE and PULSE are built bare, as the manuals list them; ARIA sends
// OPEN and CLOSE with the argument 1 (command_packet(command::open, 1)).
//
// Reading (parse_command): takes what the byte count allows and ignores any
// bytes beyond the first argument, so OPEN, CLOSE, PULSE, CONFIG and SETO
// parse the same bare, with an integer, or with a type byte and no value
// (p2os's SETO). An integer is rebuilt as one signed 16-bit value first;
// per-byte meanings (VEL2, DIGOUT, PTUPOS) are taken from that value.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string_view>

#include "borg/body/arcos/packet.hpp"

namespace borg::body::arcos {

/// Command numbers. Several share a number: 0-2 are SYNC0-2 during the
/// handshake and PULSE, OPEN, CLOSE once the connection is open.
enum class command : std::uint8_t {
    sync0 = 0,
    pulse = 0,
    sync1 = 1,
    open = 1,
    sync2 = 2,
    close = 2,
    polling = 3,      // string: sonar firing order
    enable = 4,       // int: 1 motors on, 0 off
    seta = 5,         // int: translational accel (> 0) or decel (< 0), mm/s^2
    setv = 6,         // int: maximum translational speed, mm/s
    seto = 7,         // none: odometry back to 0, 0, 0
    move = 8,         // int: drive this far, mm
    rotate = 9,       // int: rotational velocity, deg/s (old name of RVEL)
    setrv = 10,       // int: maximum rotational speed, deg/s
    vel = 11,         // int: translational velocity, mm/s
    head = 12,        // int: absolute heading, deg
    dhead = 13,       // int: heading change, deg
    say = 15,         // string: beeper (duration, tone) pairs
    joyinfo = 17,     // int: joystick packets 0 stop, 1 one, 2 continuous
    config = 18,      // int: request one CONFIG (0x20) packet
    encoder = 19,     // int: encoder packets (0x90)
    setrvdir = 20,    // int: maximum rotational speed in one direction
    rvel = 21,        // int: rotational velocity, deg/s
    dchead = 22,      // int: heading set point relative to the last one
    setra = 23,       // int: rotational accel (> 0) or decel (< 0), deg/s^2
    imurequest = 26,  // int
    sonar = 28,       // int: 1 all sonar on, 0 off (ARCOS: bits 1-4 pick arrays)
    stop = 29,        // none: stop, motors stay enabled
    digout = 30,      // int: high byte mask, low byte values
    vel2 = 32,        // int: high byte left, low byte right wheel, signed, in Vel2Divisor units
    gripper = 33,     // int: a gripper_command
    adsel = 35,       // int: analog port for the SIP's ANPORT/ANALOG
    gripperval = 36,  // int: value for GRIPPER 16 or 17
    griprequest = 37, // int: gripper packets (0xE0)
    gyrocalcw = 38,   // uint
    gyrocalccw = 39,  // uint
    iorequest = 40,   // int: IO packets (0xF0)
    ptupos = 41,      // int: high byte port, low byte pulse width
    tty2 = 42,        // string: out of aux serial port 1
    getaux = 43,      // int: read 1-200 bytes from aux port 1, 0 flushes
    bumpstall = 44,   // int: a bumpstall_mode
    tcm2 = 45,        // int: TCM2 compass modes 0-7
    joydrive = 47,    // int: 1 allows joystick driving while connected
    sonarcycle = 48,  // uint: sonar cycle, ms
    hostbaud = 50,    // int: 0 9600, 1 19200, 2 38400, 3 57600, 4 115200
    aux1baud = 51,
    aux2baud = 52,
    aux3baud = 53,
    e_stop = 55,      // none: stop at maximum deceleration
    m_stall = 56,     // int
    gyro = 58,        // int: gyro packets (0x98)
    tty4 = 60,        // string: out of aux serial port 3
    getaux3 = 61,     // int
    batteryinfo = 62, // int: battery packets (ARIA sends 62 1 on connecting; not "exit")
    tty3 = 66,        // string: out of aux serial port 2
    getaux2 = 67,     // int
    charge = 68,      // int: dock mechanism 0 release, 1 deploy
    arm_info = 70,
    arm_status = 71,
    arm_init = 72,
    arm_check = 73,
    arm_power = 74,
    arm_home = 75,
    arm_park = 76,
    arm_pos = 77,
    arm_speed = 78,
    arm_stop = 79,
    arm_autopark = 80,
    arm_grippark = 81,
    rotkp = 82,
    rotkv = 83,
    rotki = 84,
    transkp = 85,
    transkv = 86,
    transki = 87,
    revcount = 88,
    driftfactor = 89,
    soundtog = 92,    // int: 0 mutes the piezo
    ticksmm = 93,
    latvel = 110,     // int: lateral speed, mm/s (Seekur)
    lataccel = 113,
    sim_set_pose = 224,  // type byte, then x mm, y mm, th deg as 4-byte ints (simulators)
    sim_reset = 225,
    sim_lrf_enable = 230,
    sim_lrf_set_fov_start = 231,
    sim_lrf_set_fov_end = 232,
    sim_lrf_set_res = 233,
    sim_ctrl = 236,
    sim_stat = 237,
    sim_message = 238,   // string
    sim_exit = 239,      // int: exit code
    battest = 250,       // int: fake battery voltage, decivolts (0 = real)
    reset = 253,
    maintenance = 255,
};

/// Arguments of GRIPPER (33).
enum class gripper_command : std::uint8_t {
    open = 1,        // paddles fully open
    close = 2,       // paddles fully closed
    stop = 3,        // paddles stop
    lift_up = 4,     // lift to the top
    lift_down = 5,   // lift to the bottom
    lift_stop = 6,   // lift stops
    store = 7,       // close and raise
    deploy = 8,      // open and lower
    halt = 15,       // paddles and lift stop
    pressure = 16,   // GRIPPERVAL next: squeeze time after contact, 20 ms units
    lift_carry = 17, // GRIPPERVAL next: lift travel time, 20 ms units, + up, - down
};

/// Arguments of BUMPSTALL (44): which bumpers stall the robot on contact.
enum class bumpstall_mode : std::uint8_t { none = 0, front = 1, rear = 2, both = 3 };

/// The signed 16-bit range of an integer argument as ARIA sends it.
[[nodiscard]] constexpr std::int32_t clamp_arg(std::int64_t v) noexcept {
    return static_cast<std::int32_t>(v < -32768 ? -32768 : (v > 32767 ? 32767 : v));
}

/// A command with no argument.
[[nodiscard]] constexpr packet command_packet(command c) noexcept {
    return packet::make(static_cast<std::uint8_t>(c), {});
}
/// A command with an integer argument (clamped to -32768..32767).
[[nodiscard]] constexpr packet command_packet(command c, std::int64_t arg) noexcept {
    const auto a = int_arg_bytes(clamp_arg(arg));
    return packet::make(static_cast<std::uint8_t>(c), a);
}
/// A command with an unsigned 16-bit argument (GYROCALCW, SONARCYCLE, ...).
[[nodiscard]] constexpr packet command_packet_uint(command c, std::uint16_t arg) noexcept {
    const auto a = int_arg_bytes(arg);
    return packet::make(static_cast<std::uint8_t>(c), a);
}
/// A command with a string argument; with `nul`, a NUL follows the characters
/// (ARIA's comStr). Nothing if the packet would pass N = 200.
[[nodiscard]] constexpr std::optional<packet> command_packet(command c, std::string_view text,
                                                             bool nul = false) noexcept {
    return packet_writer{static_cast<std::uint8_t>(c)}.arg_string(text, nul).finish();
}

/// The VEL2 argument for wheel speeds in mm/s: each wheel rounded to a count
/// of `divisor` mm/s and clamped to a signed byte, left in the high byte,
/// right in the low byte, as one signed 16-bit value.
[[nodiscard]] constexpr std::int16_t vel2_arg(double left, double right, double divisor = 20.0) noexcept {
    const auto step = [divisor](double v) -> std::uint8_t {
        double q = divisor > 0 ? v / divisor : 0.0;
        if (!(q == q)) q = 0;  // NaN
        q = q < -128.0 ? -128.0 : (q > 127.0 ? 127.0 : q);
        const int n = static_cast<int>(q < 0 ? q - 0.5 : q + 0.5);
        return static_cast<std::uint8_t>(static_cast<std::int8_t>(n));
    };
    return static_cast<std::int16_t>(static_cast<std::uint16_t>((step(left) << 8) | step(right)));
}

/// Wheel speeds, mm/s.
struct wheel_speeds {
    double left = 0;
    double right = 0;
    friend constexpr bool operator==(const wheel_speeds&, const wheel_speeds&) noexcept = default;
};

/// A VEL2 argument back into wheel speeds in mm/s.
[[nodiscard]] constexpr wheel_speeds vel2_split(std::int16_t arg, double divisor = 20.0) noexcept {
    const auto bits = static_cast<std::uint16_t>(arg);
    const auto left = static_cast<std::int8_t>(static_cast<std::uint8_t>(bits >> 8));
    const auto right = static_cast<std::int8_t>(static_cast<std::uint8_t>(bits & 0xFF));
    return {left * divisor, right * divisor};
}

/// Client-side builders, one per command.
namespace cmd {

[[nodiscard]] constexpr packet sync0() noexcept { return command_packet(command::sync0); }
[[nodiscard]] constexpr packet sync1() noexcept { return command_packet(command::sync1); }
[[nodiscard]] constexpr packet sync2() noexcept { return command_packet(command::sync2); }
[[nodiscard]] constexpr packet pulse() noexcept { return command_packet(command::pulse); }
[[nodiscard]] constexpr packet open() noexcept { return command_packet(command::open); }
[[nodiscard]] constexpr packet close() noexcept { return command_packet(command::close); }
[[nodiscard]] constexpr packet enable(bool on) noexcept { return command_packet(command::enable, on ? 1 : 0); }
/// Translational acceleration (> 0) or deceleration (< 0), mm/s^2.
[[nodiscard]] constexpr packet seta(std::int64_t mm_s2) noexcept { return command_packet(command::seta, mm_s2); }
[[nodiscard]] constexpr packet setv(std::int64_t mm_s) noexcept { return command_packet(command::setv, mm_s); }
[[nodiscard]] constexpr packet setrv(std::int64_t deg_s) noexcept { return command_packet(command::setrv, deg_s); }
/// Rotational acceleration (> 0) or deceleration (< 0), deg/s^2.
[[nodiscard]] constexpr packet setra(std::int64_t deg_s2) noexcept { return command_packet(command::setra, deg_s2); }
[[nodiscard]] constexpr packet vel(std::int64_t mm_s) noexcept { return command_packet(command::vel, mm_s); }
[[nodiscard]] constexpr packet rvel(std::int64_t deg_s) noexcept { return command_packet(command::rvel, deg_s); }
/// Old name of RVEL.
[[nodiscard]] constexpr packet rotate(std::int64_t deg_s) noexcept { return command_packet(command::rotate, deg_s); }
/// Wheel speeds, mm/s, in steps of `divisor` (the robot's Vel2Divisor).
[[nodiscard]] constexpr packet vel2(double left, double right, double divisor = 20.0) noexcept {
    return command_packet(command::vel2, vel2_arg(left, right, divisor));
}
/// Absolute heading in the odometry frame, deg.
[[nodiscard]] constexpr packet head(std::int64_t deg) noexcept { return command_packet(command::head, deg); }
/// Heading change, deg.
[[nodiscard]] constexpr packet dhead(std::int64_t deg) noexcept { return command_packet(command::dhead, deg); }
[[nodiscard]] constexpr packet move(std::int64_t mm) noexcept { return command_packet(command::move, mm); }
[[nodiscard]] constexpr packet stop() noexcept { return command_packet(command::stop); }
[[nodiscard]] constexpr packet e_stop() noexcept { return command_packet(command::e_stop); }
[[nodiscard]] constexpr packet seto() noexcept { return command_packet(command::seto); }
[[nodiscard]] constexpr packet sonar(bool on) noexcept { return command_packet(command::sonar, on ? 1 : 0); }
/// Request one CONFIG packet (sent as CONFIG 1, as ARIA does).
[[nodiscard]] constexpr packet config() noexcept { return command_packet(command::config, 1); }
[[nodiscard]] constexpr packet bumpstall(bumpstall_mode m) noexcept {
    return command_packet(command::bumpstall, static_cast<std::int64_t>(m));
}
[[nodiscard]] constexpr packet gripper(gripper_command g) noexcept {
    return command_packet(command::gripper, static_cast<std::int64_t>(g));
}
/// The value for the last GRIPPER 16 or 17, in 20 ms units.
[[nodiscard]] constexpr packet gripperval(std::int64_t v) noexcept { return command_packet(command::gripperval, v); }
/// Digital outputs: `mask` says which bits change, `values` gives them.
[[nodiscard]] constexpr packet digout(std::uint8_t mask, std::uint8_t values) noexcept {
    return command_packet(command::digout,
                          static_cast<std::int16_t>(static_cast<std::uint16_t>((mask << 8) | values)));
}
/// Battery packets (ARIA sends 62 1 right after connecting).
[[nodiscard]] constexpr packet batteryinfo(std::int64_t v) noexcept { return command_packet(command::batteryinfo, v); }
/// Simulators only: move the true pose (mm, mm, deg), 4-byte integers.
[[nodiscard]] constexpr packet sim_set_pose(std::int32_t x_mm, std::int32_t y_mm, std::int32_t th_deg) noexcept {
    return *packet_writer{static_cast<std::uint8_t>(command::sim_set_pose)}
                .u8(arg_type_positive)
                .i32(x_mm)
                .i32(y_mm)
                .i32(th_deg)
                .finish();
}

}  // namespace cmd

/// A client command as a server reads it. Its spans (and text()) view the
/// packet it was read from, which must outlive them.
struct client_command {
    std::uint8_t number = 0;       // the command byte
    std::uint8_t arg_type = 0;     // the argument's type byte, 0 if none
    bool has_int = false;          // an integer argument with both value bytes
    std::int16_t value = 0;        // that integer, rebuilt as signed 16-bit
    std::uint16_t magnitude = 0;   // the 2 bytes as sent (the absolute value for 0x1B)
    bool has_string = false;       // a string argument
    bool string_truncated = false; // its length byte claimed more than the packet holds
    byte_span text_bytes{};        // its characters (as many as the packet holds)
    byte_span args{};              // every byte after the command byte

    [[nodiscard]] constexpr arcos::command command() const noexcept { return static_cast<arcos::command>(number); }
    [[nodiscard]] constexpr bool is(arcos::command c) const noexcept { return number == static_cast<std::uint8_t>(c); }
    /// The integer, or `fallback` when there is none (a bare OPEN, ...).
    [[nodiscard]] constexpr std::int16_t int_or(std::int16_t fallback) const noexcept {
        return has_int ? value : fallback;
    }
    /// The string argument as text (a view into the packet).
    [[nodiscard]] std::string_view text() const noexcept { return packet_reader::as_text(text_bytes); }
};

/// Reads a received client command.
[[nodiscard]] constexpr client_command parse_command(packet_view p) noexcept {
    client_command c;
    c.number = p.type();
    c.args = p.data();
    packet_reader r{p.data()};
    if (r.empty()) return c;
    c.arg_type = r.u8();
    if (c.arg_type == arg_type_positive || c.arg_type == arg_type_negative) {
        if (!r.has(2)) return c;
        c.magnitude = r.u16();
        c.has_int = true;
        const auto bits = c.arg_type == arg_type_negative ? static_cast<std::uint16_t>(0u - c.magnitude)
                                                          : c.magnitude;
        c.value = static_cast<std::int16_t>(bits);
    } else if (c.arg_type == arg_type_string) {
        c.has_string = true;
        if (r.empty()) return c;
        const std::size_t want = r.u8();
        c.string_truncated = want > r.remaining();
        c.text_bytes = r.bytes(want < r.remaining() ? want : r.remaining());
    }
    return c;
}

/// The wheel speeds (mm/s) of a VEL2 command; nothing if it has no integer.
[[nodiscard]] constexpr std::optional<wheel_speeds> vel2_of(const client_command& c, double divisor = 20.0) noexcept {
    if (!c.is(command::vel2) || !c.has_int) return std::nullopt;
    return vel2_split(c.value, divisor);
}

/// x, y, th of SETO or SIM_SET_POSE.
struct pose_args {
    std::int32_t x = 0;
    std::int32_t y = 0;
    std::int32_t th = 0;
    friend constexpr bool operator==(const pose_args&, const pose_args&) noexcept = default;
};

/// The pose a SETO asks for: 0, 0, 0 unless the type byte is followed by
/// three plain 2-byte integers x mm, y mm, th deg (as AMRISim accepts).
[[nodiscard]] constexpr pose_args seto_pose(const client_command& c) noexcept {
    packet_reader r{c.args};
    if (!r.has(7)) return {};
    r.skip(1);
    const std::int16_t x = r.i16();
    const std::int16_t y = r.i16();
    const std::int16_t th = r.i16();
    return {x, y, th};
}

/// The pose of a SIM_SET_POSE: a type byte, then three 4-byte integers.
[[nodiscard]] constexpr std::optional<pose_args> sim_set_pose_of(const client_command& c) noexcept {
    if (!c.is(command::sim_set_pose)) return std::nullopt;
    packet_reader r{c.args};
    if (!r.has(13)) return std::nullopt;
    r.skip(1);
    const std::int32_t x = r.i32();
    const std::int32_t y = r.i32();
    const std::int32_t th = r.i32();
    return pose_args{x, y, th};
}

}  // namespace borg::body::arcos
