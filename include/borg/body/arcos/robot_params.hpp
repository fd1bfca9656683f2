// borg/body/arcos/robot_params.hpp - what a robot's subclass says about its units and its body.
//
//   const auto* p = borg::body::arcos::find_params("p3dx-sh");   // from the SYNC2 reply
//   double x_mm = sip_xpos * p->dist_conv;
//
// The SIP's numbers are in robot units; the client learns the factors that
// turn them into mm, rad, mm/s from the subclass the robot names in its
// SYNC2 reply, and a server must encode with the factors of the subclass it
// names. The values here are ARIA's built-in ones for each subclass (ARIA's
// own .p files may round them: AngleConvFactor 0.00153 for 0.001534).
// Command arguments (VEL, HEAD, ...) are plain mm and degrees and are not
// scaled by these factors.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <numbers>
#include <span>
#include <string_view>

namespace borg::body::arcos {

/// Where a sonar disc sits on the robot and where it looks (robot frame:
/// x forward, y left, heading counter-clockwise from x).
struct sonar_pose {
    std::int16_t x_mm = 0;
    std::int16_t y_mm = 0;
    std::int16_t heading_deg = 0;

    [[nodiscard]] constexpr double x() const noexcept { return x_mm / 1000.0; }  // m
    [[nodiscard]] constexpr double y() const noexcept { return y_mm / 1000.0; }  // m
    [[nodiscard]] constexpr double heading() const noexcept {                    // rad
        return heading_deg * (std::numbers::pi / 180.0);
    }
};

struct robot_params {
    std::string_view subclass;
    double dist_conv = 1.0;       // mm per XPOS/YPOS unit
    double angle_conv = 0.001534; // rad per THPOS unit (about 2 pi / 4096)
    double vel_conv = 1.0;        // mm/s per L VEL/R VEL unit
    double range_conv = 1.0;      // mm per sonar range unit
    double diff_conv = 0.0056;    // rotation (rad/s) = (R VEL - L VEL) / 2 * diff_conv, wheel speeds in mm/s
    double vel2_divisor = 20.0;   // mm/s per VEL2 step
    int max_velocity = 0;         // mm/s, absolute maximum (0: unknown)
    int max_rot_velocity = 0;     // deg/s, absolute maximum (0: unknown)
    int radius = 0;               // mm (0: unknown)
    int width = 0;                // mm
    int length_front = 0;         // mm, centre of rotation to the front
    int length_rear = 0;          // mm, centre of rotation to the back
    std::uint8_t front_bumpers = 0;  // bumper bits the SIP may report (ARIA's default 5 and 5;
    std::uint8_t rear_bumpers = 0;   // whether a bump ring is fitted is another matter)
    std::span<const sonar_pose> sonar{};

    [[nodiscard]] constexpr double max_velocity_si() const noexcept { return max_velocity * 1e-3; }  // m/s (a multiply: no divide per command cycle)
    [[nodiscard]] constexpr double max_rot_velocity_si() const noexcept {                              // rad/s
        return max_rot_velocity * (std::numbers::pi / 180.0);
    }
    [[nodiscard]] constexpr double length() const noexcept { return (length_front + length_rear) / 1000.0; }  // m
};

/// The 16 sonar of the Pioneer 2-DX / 3-DX ring (ARIA's table): eight in
/// front at +-90, +-50, +-30, +-10 degrees, eight at the back facing
/// +-90, +-130, +-150, +-170 degrees. Numbered clockwise seen from above:
/// 0-7 across the front from left to right, 8-15 across the back from right
/// to left.
inline constexpr std::array<sonar_pose, 16> pioneer_dx_sonar{{
    {69, 136, 90},    {114, 119, 50},   {148, 78, 30},    {166, 27, 10},
    {166, -27, -10},  {148, -78, -30},  {114, -119, -50}, {69, -136, -90},
    {-157, -136, -90}, {-203, -119, -130}, {-237, -78, -150}, {-255, -27, -170},
    {-255, 27, 170},  {-237, 78, 150},  {-203, 119, 130}, {-157, 136, 90},
}};

/// The 16 sonar of the Pioneer 3-AT (ARIA's table).
inline constexpr std::array<sonar_pose, 16> pioneer_at_sonar{{
    {147, 136, 90},   {193, 119, 50},   {227, 79, 30},    {245, 27, 10},
    {245, -27, -10},  {227, -79, -30},  {193, -119, -50}, {147, -136, -90},
    {-144, -136, -90}, {-189, -119, -130}, {-223, -79, -150}, {-241, -27, -170},
    {-241, 27, 170},  {-223, 79, 150},  {-189, 119, 130}, {-144, 136, 90},
}};

/// The 8 sonar of the AmigoBot (ARIA's table).
inline constexpr std::array<sonar_pose, 8> amigo_sonar{{
    {70, 100, 90}, {125, 75, 41}, {144, 30, 15}, {144, -30, -15},
    {120, -75, -41}, {70, -100, -90}, {-146, -58, -145}, {-146, 58, 145},
}};

/// Pioneer 3-DX with the SH controller and ARCOS: the robot borg simulates.
inline constexpr robot_params p3dx_sh{
    .subclass = "p3dx-sh", .dist_conv = 1.0, .angle_conv = 0.001534, .vel_conv = 1.0,
    .range_conv = 1.0, .diff_conv = 0.0056, .vel2_divisor = 20.0,
    .max_velocity = 2200, .max_rot_velocity = 500,
    .radius = 250, .width = 425, .length_front = 210, .length_rear = 301,
    .front_bumpers = 5, .rear_bumpers = 5, .sonar = pioneer_dx_sonar,
};
/// The older Pioneer 3-DX with AROS / P2OS.
inline constexpr robot_params p3dx{
    .subclass = "p3dx", .dist_conv = 0.485, .angle_conv = 0.001534, .vel_conv = 1.0,
    .range_conv = 1.0, .diff_conv = 0.0056, .vel2_divisor = 20.0,
    .max_velocity = 2200, .max_rot_velocity = 500,
    .radius = 250, .width = 425, .length_front = 210, .length_rear = 301,
    .front_bumpers = 5, .rear_bumpers = 5, .sonar = pioneer_dx_sonar,
};
inline constexpr robot_params p2dx{
    .subclass = "p2dx", .dist_conv = 0.84, .angle_conv = 0.001534, .vel_conv = 1.0,
    .range_conv = 0.268, .diff_conv = 0.0056, .vel2_divisor = 20.0,
    .max_velocity = 2200, .max_rot_velocity = 500,
    .radius = 250, .width = 425, .length_front = 210, .length_rear = 301,
    .front_bumpers = 5, .rear_bumpers = 5, .sonar = pioneer_dx_sonar,
};
inline constexpr robot_params p2de{
    .subclass = "p2de", .dist_conv = 0.969, .angle_conv = 0.001534, .vel_conv = 1.0,
    .range_conv = 0.268, .diff_conv = 0.0056, .vel2_divisor = 20.0,
    .max_velocity = 2200, .max_rot_velocity = 500,
    .radius = 250, .width = 425, .length_front = 210, .length_rear = 301,
    .front_bumpers = 5, .rear_bumpers = 5, .sonar = pioneer_dx_sonar,
};
inline constexpr robot_params p3at_sh{
    .subclass = "p3at-sh", .dist_conv = 1.0, .angle_conv = 0.001534, .vel_conv = 1.0,
    .range_conv = 1.0, .diff_conv = 0.0034, .vel2_divisor = 20.0,
    .max_velocity = 1200, .max_rot_velocity = 300,
    .radius = 500, .width = 505, .length_front = 313, .length_rear = 313,
    .front_bumpers = 5, .rear_bumpers = 5, .sonar = pioneer_at_sonar,
};
inline constexpr robot_params amigo_sh{
    .subclass = "amigo-sh", .dist_conv = 1.0, .angle_conv = 0.001534, .vel_conv = 1.0,
    .range_conv = 1.0, .diff_conv = 0.011, .vel2_divisor = 20.0,
    .max_velocity = 1000, .max_rot_velocity = 300,
    .radius = 180, .width = 279, .length_front = 160, .length_rear = 170,
    .front_bumpers = 5, .rear_bumpers = 5, .sonar = amigo_sonar,
};

inline constexpr std::array<const robot_params*, 6> known_params{&p3dx_sh, &p3dx, &p2dx, &p2de, &p3at_sh, &amigo_sh};

/// The parameters of a subclass, compared without regard to case (ARIA
/// lower-cases the name); nullptr for a subclass not in the table.
[[nodiscard]] constexpr const robot_params* find_params(std::string_view subclass) noexcept {
    const auto lower = [](char c) { return c >= 'A' && c <= 'Z' ? static_cast<char>(c - 'A' + 'a') : c; };
    for (const robot_params* p : known_params) {
        if (p->subclass.size() != subclass.size()) continue;
        bool same = true;
        for (std::size_t i = 0; i != subclass.size() && same; ++i) same = lower(subclass[i]) == p->subclass[i];
        if (same) return p;
    }
    return nullptr;
}

}  // namespace borg::body::arcos
