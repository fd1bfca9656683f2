// A memory with the keys of two Pioneers, "left." and "right." (two keys
// each, as borg-gen declares them from borg_pioneer_config's copies), and
// two connections that answer nothing: enough to compile a two-robot body.
#pragma once

#include <cstddef>
#include <string_view>

#include "borg/memory.hpp"
#include "link.hpp"

namespace cf_two {
namespace keys {
struct left_robot_x {
    static constexpr std::string_view name = "left.robot.x";
    using type = double;
    static constexpr double freshness = 0.5;
    static constexpr std::size_t index = 0;
};
struct left_robot_connected {
    static constexpr std::string_view name = "left.robot.connected";
    using type = bool;
    static constexpr double freshness = 0.5;
    static constexpr std::size_t index = 1;
};
struct right_robot_x {
    static constexpr std::string_view name = "right.robot.x";
    using type = double;
    static constexpr double freshness = 0.5;
    static constexpr std::size_t index = 2;
};
struct right_robot_connected {
    static constexpr std::string_view name = "right.robot.connected";
    using type = bool;
    static constexpr double freshness = 0.5;
    static constexpr std::size_t index = 3;
};
}  // namespace keys
struct schema {
    using keys = borg::type_list<keys::left_robot_x, keys::left_robot_connected, keys::right_robot_x,
                                 keys::right_robot_connected>;
};
using memory = borg::memory<schema>;

struct two_links {
    cf_body::quiet_peer peer_a, peer_b;
    borg::body::pioneer_connection<cf_body::link> a{cf_body::link{peer_a}};
    borg::body::pioneer_connection<cf_body::link> b{cf_body::link{peer_b}};
};
}  // namespace cf_two
