// Byte strings for the ARCOS and simulator tests: from hex text, to hex
// text, and from a packet or span.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "borg/body/arcos/packet.hpp"

namespace borg_test {

using bytes = std::vector<std::uint8_t>;

/// "fa fb 03 00" (anything but hex digits ignored) as bytes.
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

/// Bytes as "fa fb 03 00".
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

inline bytes of(borg::body::arcos::byte_span s) { return {s.begin(), s.end()}; }
inline bytes of(const borg::body::arcos::packet& p) { return of(p.wire()); }

}  // namespace borg_test
