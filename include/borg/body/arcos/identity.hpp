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
// read_sync2_reply() says what is wrong with a reply it cannot read (no
// data at all, or which string is missing).
//
// Whatever the robot names itself is the robot's text, not ours: before
// any of it goes into a message, escape_text() makes it safe to print.
//   char out[64];
//   std::size_t n = borg::body::arcos::escape_text(who->name, out, sizeof out);
// Bytes under 0x20 and DEL become \xNN (ESC is \x1B), and so does each byte
// of an invalid UTF-8 sequence (a stray continuation byte, an overlong or
// cut sequence, a surrogate, anything past U+10FFFF), of a C1 control
// (U+0080-U+009F) and of a bidirectional override (U+202A-U+202E,
// U+2066-U+2069). Printable ASCII and other valid UTF-8 pass unchanged, so
// a normal name reads as it was sent. Text that does not fit is cut
// between whole characters and ends in "...".
#pragma once

#include <cstddef>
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

/// What is wrong with a SYNC2 reply.
enum class sync2_fault : std::uint8_t {
    none,         // read
    not_sync2,    // not packet type 2
    no_data,      // a bare echo: no strings at all
    no_class,     // it ends after the name
    no_subclass,  // it ends after the class
};

/// Reads a SYNC2 reply into `id` as far as it goes (the strings read stay
/// there, also when a later one is missing): type 2 and three strings (a
/// missing last NUL is forgiven; a missing string is not).
[[nodiscard]] inline sync2_fault read_sync2_reply(packet_view p, robot_identity& id) noexcept {
    id = {};
    if (p.type() != 2) return sync2_fault::not_sync2;
    packet_reader r{p};
    if (r.empty()) return sync2_fault::no_data;
    id.name = r.cstring();
    if (r.empty()) return sync2_fault::no_class;
    id.robot_class = r.cstring();
    if (r.empty()) return sync2_fault::no_subclass;
    id.subclass = r.cstring();
    return sync2_fault::none;
}

/// Reads a SYNC2 reply: nothing if read_sync2_reply() finds a fault.
[[nodiscard]] inline std::optional<robot_identity> parse_sync2_reply(packet_view p) noexcept {
    robot_identity id;
    if (read_sync2_reply(p, id) != sync2_fault::none) return std::nullopt;
    return id;
}

namespace detail {
/// The length of the valid UTF-8 sequence at s[i] (0: not one), as the
/// Unicode standard's table of well-formed byte sequences has it.
[[nodiscard]] constexpr std::size_t utf8_length(std::string_view s, std::size_t i) noexcept {
    const auto at = [&](std::size_t k) { return static_cast<unsigned char>(s[k]); };
    const unsigned char b = at(i);
    const auto cont = [&](std::size_t k, unsigned char lo = 0x80, unsigned char hi = 0xBF) {
        return k < s.size() && at(k) >= lo && at(k) <= hi;
    };
    if (b < 0x80) return 1;
    if (b >= 0xC2 && b <= 0xDF) return cont(i + 1) ? 2 : 0;
    if (b >= 0xE0 && b <= 0xEF) {
        const unsigned char lo = b == 0xE0 ? 0xA0 : 0x80;
        const unsigned char hi = b == 0xED ? 0x9F : 0xBF;  // no surrogates
        return cont(i + 1, lo, hi) && cont(i + 2) ? 3 : 0;
    }
    if (b >= 0xF0 && b <= 0xF4) {
        const unsigned char lo = b == 0xF0 ? 0x90 : 0x80;
        const unsigned char hi = b == 0xF4 ? 0x8F : 0xBF;  // up to U+10FFFF
        return cont(i + 1, lo, hi) && cont(i + 2) && cont(i + 3) ? 4 : 0;
    }
    return 0;
}
/// Whether the valid sequence of n bytes at s[i] is a C1 control or a bidirectional override.
[[nodiscard]] constexpr bool utf8_control(std::string_view s, std::size_t i, std::size_t n) noexcept {
    const auto at = [&](std::size_t k) { return static_cast<unsigned char>(s[i + k]); };
    if (n == 2) return at(0) == 0xC2 && at(1) <= 0x9F;
    if (n == 3 && at(0) == 0xE2) {
        return (at(1) == 0x80 && at(2) >= 0xAA && at(2) <= 0xAE) || (at(1) == 0x81 && at(2) >= 0xA6 && at(2) <= 0xA9);
    }
    return false;
}
}  // namespace detail

/// Robot-supplied text made safe to print (see the top of this file) into
/// out[0..cap); returns the characters written (no NUL is added). With
/// `lower_case`, ASCII letters come out lower-cased (as ARIA reads a
/// subclass); an escape's hex digits stay as written.
[[nodiscard]] constexpr std::size_t escape_text(std::string_view in, char* out, std::size_t cap,
                                               bool lower_case = false) noexcept {
    constexpr char hex[] = "0123456789ABCDEF";
    std::size_t pos = 0;
    std::size_t safe = 0;  // the last boundary that leaves room for "..."
    for (std::size_t i = 0; i < in.size();) {
        char unit[16]{};
        std::size_t len = 0;
        std::size_t n = detail::utf8_length(in, i);
        const auto b = static_cast<unsigned char>(in[i]);
        const bool escape = n == 0 || (n == 1 && (b < 0x20 || b == 0x7F)) || detail::utf8_control(in, i, n);
        if (n == 0) n = 1;  // an invalid byte: escaped alone, the next one read afresh
        for (std::size_t k = 0; k != n; ++k) {
            const auto c = static_cast<unsigned char>(in[i + k]);
            if (escape) {
                unit[len++] = '\\';
                unit[len++] = 'x';
                unit[len++] = hex[c >> 4];
                unit[len++] = hex[c & 0x0F];
            } else {
                unit[len++] = static_cast<char>(lower_case && c >= 'A' && c <= 'Z' ? c - 'A' + 'a' : c);
            }
        }
        if (pos + len > cap) {
            pos = safe;
            for (std::size_t k = 0; k != 3 && pos < cap; ++k) out[pos++] = '.';
            return pos;
        }
        for (std::size_t k = 0; k != len; ++k) out[pos++] = unit[k];
        if (pos + 3 <= cap) safe = pos;
        i += n;
    }
    return pos;
}

}  // namespace borg::body::arcos
