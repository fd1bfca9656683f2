// borg/body/robot_keys.hpp - which memory keys each Pioneer of a body writes.
//
//   # CMake: one prefixed copy of config/pioneer.config per robot
//   borg_pioneer_config(left. LEFT_CONFIG)     # left.robot.x, left.gripper.beam, left.robot.sonar, ...
//   borg_pioneer_config(right. RIGHT_CONFIG)
//   borg_generate(TARGET app CONFIG behaviors.config ${LEFT_CONFIG} ${RIGHT_CONFIG} NAMESPACE my)
//
//   // C++: the prefixes, one per connection, in the body's type
//   borg::body::body_controller body{borg::body::robot_keys<"left.", "right.">{}, left_conn, right_conn};
//   body.update(exec.memory());      // pioneer(0) writes left.robot.x ..., pioneer(1) right.robot.x ...
//   m.value(my::mem::right_robot_x)  // in conditions: m.isnow(right.robot.x >= 1.0)
//
// Unit i of a body writes the keys of config/pioneer.config (the list in
// robot_memory.hpp) with the i-th prefix put before each name: "left." makes
// "left.robot.x", whose C++ name is left_robot_x. A prefix is compile-time
// (keys are looked up by name at compile time), one per unit, and no two
// units share one. borg_pioneer_config takes prefixes that are one or more
// names each followed by '.'; borg-gen checks the prefixed keys as any
// others (docs/config-names.md: "m." is refused, a word of the condition
// language, at its line of the copy). The empty prefix "" is the plain keys.
//
// A body of one Pioneer needs none of this: `body_controller body{robot}`
// writes the plain keys (robot_keys<>, the default), and a schema that
// declares only some of them, or none, still compiles. A body given
// prefixes checks, where update(memory) is instantiated, that the schema
// declares at least one key of each unit's prefix: a prefix none of whose
// keys is declared (a typo, or a config generated without that robot's
// copy) is a static_assert whose instantiation names the unit and the
// prefix. A body of several Pioneers without prefixes may update() but not
// update(memory): several robots cannot write the same keys.
#pragma once

#include <array>
#include <cstddef>
#include <string_view>
#include <tuple>
#include <type_traits>
#include <utility>

#include "borg/fixed_string.hpp"
#include "borg/memory_schema.hpp"
#include "borg/type_list.hpp"

namespace borg::body {

/// The key prefix of each Pioneer of a body, in the order of its connections:
/// robot_keys<"left.", "right.">. robot_keys<> is the one-robot default (the
/// plain keys, unchecked).
template <fixed_string... Prefixes>
struct robot_keys {
    static constexpr std::size_t size = sizeof...(Prefixes);
    static constexpr std::tuple<std::remove_cvref_t<decltype(Prefixes)>...> prefixes{Prefixes...};
};

template <class K>
inline constexpr bool is_robot_keys_v = false;
template <fixed_string... P>
inline constexpr bool is_robot_keys_v<robot_keys<P...>> = true;

/// The names of the keys a Pioneer's state is written to (config/pioneer.config),
/// without a prefix.
inline constexpr std::array<std::string_view, 25> robot_key_names{
    "robot.x",        "robot.y",        "robot.th",           "robot.vel",       "robot.rotvel",
    "robot.battery",  "robot.stalled",  "robot.bumped",       "robot.bumped_front", "robot.bumped_rear",
    "robot.motors",   "robot.estop",    "robot.connected",    "gripper.open",    "gripper.closed",
    "gripper.up",     "gripper.down",   "gripper.moving",     "gripper.beam",    "gripper.outer_beam",
    "robot.sonar",    "sonar.front",    "sonar.rear",         "sonar.left",      "sonar.right"};

/// "<a><b>": a key's full name, prefix and name.
template <std::size_t A, std::size_t B>
[[nodiscard]] constexpr fixed_string<A + B> join(const fixed_string<A>& a, const fixed_string<B>& b) noexcept {
    fixed_string<A + B> out;
    for (std::size_t i = 0; i != A; ++i) out.chars[i] = a.chars[i];
    for (std::size_t i = 0; i != B; ++i) out.chars[A + i] = b.chars[i];
    return out;
}

/// Whether `name` is `prefix` followed by one of robot_key_names.
[[nodiscard]] constexpr bool is_robot_key(std::string_view name, std::string_view prefix) noexcept {
    if (name.substr(0, prefix.size()) != prefix) return false;
    const std::string_view rest = name.substr(prefix.size());
    for (const auto k : robot_key_names) {
        if (k == rest) return true;
    }
    return false;
}

namespace detail {
template <class Keys>
struct declares_robot_key;
template <class... K>
struct declares_robot_key<type_list<K...>> {
    static constexpr bool with(std::string_view prefix) noexcept { return (is_robot_key(K::name, prefix) || ...); }
};
}  // namespace detail

/// Whether Schema declares at least one Pioneer key with Prefix.
template <memory_schema Schema, fixed_string Prefix>
inline constexpr bool declares_robot_keys_v = detail::declares_robot_key<typename Schema::keys>::with(Prefix.view());

namespace detail {
template <char... C>
inline constexpr char prefix_text[] = {C..., '\0'};

template <std::size_t Unit, memory_schema Schema, char... Prefix>
constexpr void pioneer_keys_declared() noexcept {
    static_assert(declares_robot_key<typename Schema::keys>::with(std::string_view{prefix_text<Prefix...>, sizeof...(Prefix)}),
                  "borg body: the memory declares no key of pioneer(Unit) with its prefix (the unit's number and the "
                  "prefix's characters follow the schema in this check's template arguments): a typo in "
                  "robot_keys<...>, or the config generated without this robot's borg_pioneer_config(<prefix> <var>) "
                  "copy of config/pioneer.config");
}
template <std::size_t Unit, fixed_string Prefix, memory_schema Schema, std::size_t... I>
constexpr void check_robot_keys(std::index_sequence<I...>) noexcept {
    pioneer_keys_declared<Unit, Schema, Prefix.chars[I]...>();
}
}  // namespace detail

/// The check of one unit's prefix: a build error, whose instantiation names
/// the unit and the prefix, if Schema declares no Pioneer key with Prefix.
template <std::size_t Unit, fixed_string Prefix, memory_schema Schema>
constexpr void check_robot_keys_declared() noexcept {
    detail::check_robot_keys<Unit, Prefix, Schema>(std::make_index_sequence<Prefix.size()>{});
}

/// Whether no two of the prefixes are equal.
template <fixed_string... P>
[[nodiscard]] constexpr bool distinct_prefixes(robot_keys<P...>) noexcept {
    const std::array<std::string_view, sizeof...(P)> all{P.view()...};
    for (std::size_t i = 0; i != all.size(); ++i) {
        for (std::size_t j = i + 1; j != all.size(); ++j) {
            if (all[i] == all[j]) return false;
        }
    }
    return true;
}

}  // namespace borg::body
