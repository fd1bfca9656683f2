// borg/body/robot_memory.hpp - a Pioneer's state written into memory keys.
//
//   borg::body::write_robot_state(exec.memory(), robot.state(), now);
//
// Writes whichever of these keys the memory's schema declares (config/
// pioneer.config declares them all; a schema without some still compiles):
//
//   robot.x, robot.y, robot.th    float  m, m, rad: the unwrapped odometry (th in (-pi, pi])
//   robot.vel                     float  m/s, mean of the wheels
//   robot.rotvel                  float  rad/s, counter-clockwise positive
//   robot.battery                 float  V
//   robot.stalled                 bool   either wheel stalled
//   robot.bumped                  bool   any bumper pressed
//   robot.bumped_front            bool   any front bumper
//   robot.bumped_rear             bool   any rear bumper
//   robot.motors                  bool   motors enabled
//   robot.estop                   bool   the e-stop (FLAGS bit 5)
//   robot.connected               bool   SIPs flowing (written on every call, with or without a SIP)
//   gripper.open, gripper.closed  bool   paddles fully open / fully closed (GRIP_STATE)
//   gripper.up, gripper.down      bool   lift at the top / at the bottom
//   gripper.moving                bool   paddles or lift moving
//   gripper.beam                  bool   the inner break-beam is broken (DIGIN 0x08)
//   gripper.outer_beam            bool   the outer break-beam is broken (DIGIN 0x04)
//   sonar.front, sonar.rear       float  m: the nearest range of the discs looking
//   sonar.left, sonar.right       float     ahead (within 45 degrees), behind, left, right
//   robot.sonar                   float[N] m: disc i's range in element i
//
// The gripper keys are written only when the SIP carries GRIP_STATE (and the
// beams only with DIGIN); a sonar key only when a disc of its group was read
// in this SIP. robot.sonar is an array key of any length N: element i is
// written, with the SIP's time, when disc i was read in this SIP (a SIP
// carries only some discs), so each element has its own freshness; discs
// the robot has beyond N are ignored, elements beyond its discs are never
// written. A key declared with another type than the one above is a build
// error naming the key.
//
// With a key prefix (robot_keys.hpp), write_robot_state<"left.">(memory,
// state, now) writes the same keys each with the prefix before its name
// (left.robot.x, left.robot.sonar, ...): one robot's state among several.
// robot_keys.hpp's robot_key_names lists the names above.
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <type_traits>

#include "borg/body/arcos/sip.hpp"
#include "borg/body/pioneer_connection.hpp"
#include "borg/body/robot_keys.hpp"
#include "borg/fixed_string.hpp"
#include "borg/memory.hpp"
#include "borg/memory_schema.hpp"
#include "borg/time.hpp"

namespace borg::body {

/// Writes `v` to the key called Prefix + Name if the memory's schema
/// declares it. Returns whether it did.
template <fixed_string Name, fixed_string Prefix = "", class Memory, class V>
constexpr bool write_if_declared(Memory& memory, const V& v, seconds now) noexcept {
    using K = find_key_t<typename Memory::schema, join(Prefix, Name)>;
    if constexpr (std::is_void_v<K>) {
        return false;
    } else {
        using T = typename K::type;
        if constexpr (std::is_same_v<V, bool>) {
            static_assert(std::is_same_v<T, bool>, "borg body: this robot key must be declared \"bool\" in [memory]");
        } else {
            static_assert(std::is_same_v<T, double>, "borg body: this robot key must be declared \"float\" in [memory]");
        }
        return memory.template write<K>(v, now) == write_status::ok;
    }
}

/// Writes each disc read in the last SIP into element i of the float array
/// key robot.sonar (Prefix + robot.sonar), if the schema declares it.
template <fixed_string Prefix = "", class Memory>
constexpr void write_sonar_ranges(Memory& memory, const pioneer_state& s, seconds now) noexcept {
    using K = find_key_t<typename Memory::schema, join(Prefix, fixed_string{"robot.sonar"})>;
    if constexpr (!std::is_void_v<K>) {
        static_assert(array_key<K> && std::is_same_v<typename K::type, double>,
                      "borg body: robot.sonar must be declared \"float[N]\" in [memory]");
        if constexpr (array_key<K>) {
            const std::size_t discs = s.params ? s.params->sonar.size() : arcos::max_sonar;
            for (std::size_t i = 0; i != K::extent && i != discs && i != arcos::max_sonar; ++i) {
                const auto& r = s.sip.sonar[i];
                if (r.fresh) memory.write(K{}, i, r.range, now);
            }
        }
    }
}

/// Which way a sonar disc looks.
enum class sonar_group : std::uint8_t { front, left, rear, right };

[[nodiscard]] constexpr sonar_group group_of(const arcos::sonar_pose& p) noexcept {
    int h = p.heading_deg % 360;
    if (h > 180) h -= 360;
    if (h <= -180) h += 360;
    if (h >= -45 && h <= 45) return sonar_group::front;
    if (h > 45 && h < 135) return sonar_group::left;
    if (h < -45 && h > -135) return sonar_group::right;
    return sonar_group::rear;
}

/// The nearest range (m) of each group's discs (indexed by sonar_group)
/// seen at all, for the groups with a disc read in the last SIP; NaN for
/// the others. One pass over the discs, readings ordered by their raw value.
[[nodiscard]] inline std::array<double, 4> nearest_sonars(const pioneer_state& s) noexcept {
    std::array<double, 4> out{std::nan(""), std::nan(""), std::nan(""), std::nan("")};
    if (!s.params) return out;
    const auto poses = s.params->sonar;
    std::array<const arcos::sonar_reading*, 4> best{};
    std::array<bool, 4> fresh{};
    for (std::size_t i = 0; i != poses.size() && i != arcos::max_sonar; ++i) {
        const auto& r = s.sip.sonar[i];
        if (!r.seen) continue;
        const auto g = static_cast<std::size_t>(group_of(poses[i]));
        fresh[g] = fresh[g] || r.fresh;
        if (!best[g] || r.raw < best[g]->raw) best[g] = &r;
    }
    for (std::size_t g = 0; g != out.size(); ++g)
        if (fresh[g]) out[g] = best[g]->range;
    return out;
}

/// The nearest range (m) of the discs of `g` seen at all, if one of them
/// was read in the last SIP; NaN if none was.
[[nodiscard]] inline double nearest_sonar(const pioneer_state& s, sonar_group g) noexcept {
    return nearest_sonars(s)[static_cast<std::size_t>(g)];
}

/// Writes robot.connected alone (between SIPs, or when they stopped).
template <fixed_string Prefix = "", class Memory>
constexpr void write_connection_state(Memory& memory, const pioneer_state& s, seconds now) noexcept {
    write_if_declared<"robot.connected", Prefix>(memory, s.connected, now);
}

/// Writes the robot's state after a SIP into the keys `memory` declares
/// (each name after Prefix).
template <fixed_string Prefix = "", class Memory>
void write_robot_state(Memory& memory, const pioneer_state& s, seconds now) noexcept {
    write_connection_state<Prefix>(memory, s, now);
    if (s.sips == 0) return;  // nothing known yet
    const arcos::robot_state& r = s.sip;
    write_if_declared<"robot.x", Prefix>(memory, s.pose.x, now);
    write_if_declared<"robot.y", Prefix>(memory, s.pose.y, now);
    write_if_declared<"robot.th", Prefix>(memory, s.pose.th, now);
    write_if_declared<"robot.vel", Prefix>(memory, r.vel, now);
    write_if_declared<"robot.rotvel", Prefix>(memory, r.rot_vel, now);
    write_if_declared<"robot.battery", Prefix>(memory, r.battery, now);
    write_if_declared<"robot.stalled", Prefix>(memory, r.left_stall || r.right_stall, now);
    write_if_declared<"robot.bumped", Prefix>(memory, r.front_bumpers != 0 || r.rear_bumpers != 0, now);
    write_if_declared<"robot.bumped_front", Prefix>(memory, r.front_bumpers != 0, now);
    write_if_declared<"robot.bumped_rear", Prefix>(memory, r.rear_bumpers != 0, now);
    write_if_declared<"robot.motors", Prefix>(memory, r.motors_enabled, now);
    write_if_declared<"robot.estop", Prefix>(memory, r.estop, now);
    if (r.has(arcos::sip_tail::grip_state)) {
        write_if_declared<"gripper.open", Prefix>(memory, r.paddles == arcos::paddle_state::open, now);
        write_if_declared<"gripper.closed", Prefix>(memory, r.paddles == arcos::paddle_state::closed, now);
        write_if_declared<"gripper.up", Prefix>(memory, r.lift == arcos::lift_state::up, now);
        write_if_declared<"gripper.down", Prefix>(memory, r.lift == arcos::lift_state::down, now);
        write_if_declared<"gripper.moving", Prefix>(
            memory, r.paddles == arcos::paddle_state::moving || r.lift == arcos::lift_state::moving, now);
    }
    if (r.has(arcos::sip_tail::digin)) {
        write_if_declared<"gripper.beam", Prefix>(memory, (r.digin & arcos::digin_inner_beam) != 0, now);
        write_if_declared<"gripper.outer_beam", Prefix>(memory, (r.digin & arcos::digin_outer_beam) != 0, now);
    }
    using schema = typename Memory::schema;
    constexpr auto declared = []<fixed_string Name>() { return !std::is_void_v<find_key_t<schema, join(Prefix, Name)>>; };
    std::array<double, 4> nearest{};  // computed once, if any of the four keys is declared
    if constexpr (declared.template operator()<"sonar.front">() || declared.template operator()<"sonar.rear">() ||
                  declared.template operator()<"sonar.left">() || declared.template operator()<"sonar.right">())
        nearest = nearest_sonars(s);
    const auto sonar = [&]<fixed_string Name>(sonar_group g) {
        if constexpr (declared.template operator()<Name>()) {
            const double d = nearest[static_cast<std::size_t>(g)];
            if (!std::isnan(d)) write_if_declared<Name, Prefix>(memory, d, now);
        }
    };
    sonar.template operator()<"sonar.front">(sonar_group::front);
    sonar.template operator()<"sonar.rear">(sonar_group::rear);
    sonar.template operator()<"sonar.left">(sonar_group::left);
    sonar.template operator()<"sonar.right">(sonar_group::right);
    write_sonar_ranges<Prefix>(memory, s, now);
}

}  // namespace borg::body
