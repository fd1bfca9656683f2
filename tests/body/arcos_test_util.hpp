// Helpers for the ARCOS tests: byte strings from hex, and a decoder
// callback that keeps what it is given.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "borg/body/arcos/decoder.hpp"
#include "borg/body/arcos/packet.hpp"

namespace arcos_test {

using bytes = std::vector<std::uint8_t>;

/// "fa fb 03 00" (spaces and parentheses ignored) as bytes.
inline bytes hex(std::string_view text) {
    bytes out;
    int high = -1;
    for (const char c : text) {
        int v = -1;
        if (c >= '0' && c <= '9') v = c - '0';
        if (c >= 'a' && c <= 'f') v = c - 'a' + 10;
        if (c >= 'A' && c <= 'F') v = c - 'A' + 10;
        if (v < 0) continue;
        if (high < 0) {
            high = v;
        } else {
            out.push_back(static_cast<std::uint8_t>(high * 16 + v));
            high = -1;
        }
    }
    return out;
}

inline bytes of(borg::body::arcos::byte_span s) { return {s.begin(), s.end()}; }
inline bytes of(const borg::body::arcos::packet& p) { return of(p.wire()); }

inline bytes cat(std::initializer_list<bytes> parts) {
    bytes out;
    for (const auto& p : parts) out.insert(out.end(), p.begin(), p.end());
    return out;
}

inline std::string to_hex(const bytes& b) {
    static constexpr char digits[] = "0123456789abcdef";
    std::string s;
    for (const auto c : b) {
        if (!s.empty()) s += ' ';
        s += digits[c >> 4];
        s += digits[c & 15];
    }
    return s;
}

/// A decoder callback that copies every packet it gets.
struct collector {
    std::vector<bytes> packets;
    void operator()(borg::body::arcos::packet_view p) { packets.push_back(of(p.wire())); }
};

}  // namespace arcos_test
