// borg/body/arcos/odometry.hpp - a continuous pose from the SIP's wrapping counters.
//
//   borg::body::arcos::odometry odo;
//   // for each SIP:  const auto pose = odo.update(state, borg::body::arcos::p3dx_sh);
//
// XPOS and YPOS count in 15 bits and wrap at 0x8000 units (32.768 m on a
// p3dx-sh), THPOS wraps once per revolution. The odometry keeps the last
// counters and adds up their changes, unwrapping as ARIA does: a step of
// more than 0x1000 units one way is taken as a wrap the other way. The
// first SIP gives the pose its counters say; later ones add to it. A robot
// that moves more than 0x1000 units between two SIPs cannot be followed;
// after SETO (counters back to 0) call reset().
#pragma once

#include <cstdint>
#include <limits>
#include <numbers>

#include "borg/body/arcos/robot_params.hpp"
#include "borg/body/arcos/sip.hpp"

namespace borg::body::arcos {

struct pose {
    double x = 0;   // m
    double y = 0;   // m
    double th = 0;  // rad, in (-pi, pi]
};

class odometry {
public:
    /// Counter steps bigger than this are wraps.
    static constexpr std::int32_t wrap_threshold = 0x1000;
    static constexpr std::int32_t counter_range = 0x8000;

    /// Forgets the counters: the next SIP starts again from its own pose.
    constexpr void reset() noexcept { started_ = false; }

    /// The pose after a SIP with these counters (XPOS, YPOS as sent, THPOS).
    constexpr pose update(std::uint16_t xpos, std::uint16_t ypos, std::int16_t thpos,
                          const robot_params& p) noexcept {
        const std::int32_t x = xpos & 0x7FFF;
        const std::int32_t y = ypos & 0x7FFF;
        conv_ = p.dist_conv;
        angle_conv_ = p.angle_conv;
        if (!started_) {
            started_ = true;
            x_units_ = x;
            y_units_ = y;
            th_units_ = thpos;
        } else {
            x_units_ += unwrap(x - last_x_);
            y_units_ += unwrap(y - last_y_);
            th_units_ += unwrap_angle(thpos - last_th_, p);
        }
        last_x_ = x;
        last_y_ = y;
        last_th_ = thpos;
        return current();
    }
    constexpr pose update(const robot_state& s, const robot_params& p) noexcept {
        return update(s.xpos, s.ypos, s.thpos, p);
    }

    [[nodiscard]] constexpr bool started() const noexcept { return started_; }
    [[nodiscard]] constexpr pose current() const noexcept {
        return {static_cast<double>(x_units_) * conv_ * detail::per_thousand,
                static_cast<double>(y_units_) * conv_ * detail::per_thousand,
                detail::normalize_angle(static_cast<double>(last_th_) * angle_conv_)};
    }
    /// The heading with whole turns counted (rad, continuous).
    [[nodiscard]] constexpr double total_rotation() const noexcept {
        return static_cast<double>(th_units_) * angle_conv_;
    }
    /// The unwrapped counters.
    [[nodiscard]] constexpr std::int64_t x_units() const noexcept { return x_units_; }
    [[nodiscard]] constexpr std::int64_t y_units() const noexcept { return y_units_; }

private:
    static constexpr std::int32_t unwrap(std::int32_t d) noexcept {
        if (d > wrap_threshold) d -= counter_range;
        if (d < -wrap_threshold) d += counter_range;
        return d;
    }
    /// Units per revolution for angle_conv (4096 for every Pioneer); 0 if absurd.
    static constexpr std::int32_t units_per_rev(double angle_conv) noexcept {
        const double per_rev = angle_conv > 0 ? 2 * std::numbers::pi / angle_conv : 4096.0;
        if (!(per_rev >= 16 && per_rev <= 65536)) return 0;
        return static_cast<std::int32_t>(per_rev + 0.5);
    }
    constexpr std::int32_t unwrap_angle(std::int32_t d, const robot_params& p) noexcept {
        if (p.angle_conv != rev_for_) {  // a divide: once per robot, not per SIP
            rev_for_ = p.angle_conv;
            rev_ = units_per_rev(p.angle_conv);
        }
        const std::int32_t rev = rev_;
        if (rev == 0) return d;
        while (d >= rev / 2) d -= rev;
        while (d < -rev / 2) d += rev;
        return d;
    }

    bool started_ = false;
    std::int32_t last_x_ = 0;
    std::int32_t last_y_ = 0;
    std::int32_t last_th_ = 0;
    std::int64_t x_units_ = 0;
    std::int64_t y_units_ = 0;
    std::int64_t th_units_ = 0;
    double conv_ = 1.0;
    double angle_conv_ = 0.001534;
    double rev_for_ = std::numeric_limits<double>::quiet_NaN();  // the angle_conv rev_ is for (NaN: none yet)
    std::int32_t rev_ = 0;
};

}  // namespace borg::body::arcos
