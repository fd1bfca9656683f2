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
#include "../support/byte_strings.hpp"

namespace arcos_test {

using borg_test::bytes;
using borg_test::hex;
using borg_test::of;
using borg_test::to_hex;

inline bytes cat(std::initializer_list<bytes> parts) {
    bytes out;
    for (const auto& p : parts) out.insert(out.end(), p.begin(), p.end());
    return out;
}

/// A decoder callback that copies every packet it gets.
struct collector {
    std::vector<bytes> packets;
    void operator()(borg::body::arcos::packet_view p) { packets.push_back(of(p.wire())); }
};

}  // namespace arcos_test
