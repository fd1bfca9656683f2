// borg/body/arcos/identity.hpp - the handshake's replies: SYNC echoes and who the robot is.
//
//   auto reply = borg::body::arcos::encode_sync2_reply("borg", "p3dx-sh");   // server
//   auto who = borg::body::arcos::parse_sync2_reply(p);                      // client
//   if (who) params = borg::body::arcos::find_params(who->subclass);
//
// The robot answers SYNC0 and SYNC1 with a bare packet of the same number
// (the same bytes as the command), and SYNC2 with packet type 2 holding
// three NUL-terminated strings: the robot's name, its class ("Pioneer") and
// its subclass ("p3dx-sh", ...). The client picks its conversion factors
// from the subclass; ARIA refuses a subclass it has no parameters for.
#pragma once

#include <cstdint>
#include <optional>
#include <string_view>

#include "borg/body/arcos/packet.hpp"

namespace borg::body::arcos {

/// The echo of SYNC0 (0), SYNC1 (1) or SYNC2's number (2): a bare packet.
[[nodiscard]] constexpr packet sync_echo(std::uint8_t number) noexcept { return *packet_writer{number}.finish(); }

/// The SYNC2 reply; nothing if the strings do not fit in N = 200 or hold a NUL.
[[nodiscard]] constexpr std::optional<packet> encode_sync2_reply(std::string_view name, std::string_view subclass,
                                                                 std::string_view robot_class = "Pioneer") noexcept {
    return packet_writer{2}.cstring(name).cstring(robot_class).cstring(subclass).finish();
}

/// Who a robot says it is (views into the packet).
struct robot_identity {
    std::string_view name;
    std::string_view robot_class;
    std::string_view subclass;
};

/// Reads a SYNC2 reply: type 2 and three strings (a missing last NUL is
/// forgiven; a missing string is not).
[[nodiscard]] inline std::optional<robot_identity> parse_sync2_reply(packet_view p) noexcept {
    if (p.type() != 2) return std::nullopt;
    packet_reader r{p};
    robot_identity id;
    if (r.empty()) return std::nullopt;
    id.name = r.cstring();
    if (r.empty()) return std::nullopt;
    id.robot_class = r.cstring();
    if (r.empty()) return std::nullopt;
    id.subclass = r.cstring();
    return id;
}

}  // namespace borg::body::arcos
