// What the client builds in place of the general tools, checked against
// them: packet::make against packet_writer for every command number and
// argument class, config_sip_cycle() against parse_config() on whole and
// cut CONFIG packets, text's in-place formatting (append_format,
// append_with) against one snprintf of the whole, and escape_text's
// lower-casing against lower-casing first.
#include <array>
#include <cctype>
#include <cstdint>
#include <cstdio>
#include <string>

#include <doctest/doctest.h>

#include "borg/body/arcos/commands.hpp"
#include "borg/body/arcos/config_packet.hpp"
#include "borg/body/arcos/identity.hpp"
#include "borg/body/arcos/packet.hpp"
#include "borg/body/transport.hpp"

namespace arcos = borg::body::arcos;

TEST_CASE("packet::make and command_packet give packet_writer's bytes") {
    for (int c = 0; c != 256; ++c) {
        const auto type = static_cast<std::uint8_t>(c);
        CHECK(arcos::command_packet(static_cast<arcos::command>(c)) == *arcos::packet_writer{type}.finish());
        for (const std::int64_t arg : {0LL, 1LL, -1LL, 255LL, 256LL, -256LL, 32767LL, -32768LL, 40000LL, -99999LL}) {
            const auto want = *arcos::packet_writer{type}.arg_int(arcos::clamp_arg(arg)).finish();
            CHECK(arcos::command_packet(static_cast<arcos::command>(c), arg) == want);
        }
        CHECK(arcos::command_packet_uint(static_cast<arcos::command>(c), 65535) ==
              *arcos::packet_writer{type}.arg_int(65535).finish());
    }
    std::array<std::uint8_t, 252> data{};
    for (std::size_t i = 0; i != data.size(); ++i) data[i] = static_cast<std::uint8_t>(i * 7 + 1);
    for (const std::size_t n : {0u, 1u, 2u, 3u, 196u, 197u, 251u, 252u}) {
        const arcos::byte_span d{data.data(), n};
        const auto want = *arcos::packet_writer{0x20, arcos::max_count}.bytes(d).finish();
        const auto got = arcos::packet::make(0x20, d);
        CHECK(got == want);
        CHECK(arcos::packet_view::from_wire(got.wire()).has_value());
    }
    std::array<std::uint8_t, 253> too_long{};
    CHECK(arcos::packet::make(0x20, too_long).empty());  // the count would pass 255
    static_assert(arcos::command_packet(arcos::command::vel, 250).wire().size() == 9);
}

TEST_CASE("config_sip_cycle reads what parse_config reads") {
    arcos::robot_config c;
    c.sip_cycle = 50;
    const auto whole = *arcos::encode_config(c);
    REQUIRE(arcos::parse_config(whole.view()));
    CHECK(arcos::config_sip_cycle(whole.view()) == std::optional<std::uint8_t>{50});
    // Cut after each data byte: both give nothing exactly where the required fields end.
    const auto data = whole.view().data();
    int readable = 0;
    for (std::size_t n = 0; n <= data.size(); ++n) {
        const auto p = arcos::packet::make(arcos::config_packet_type, data.first(n));
        const auto full = arcos::parse_config(p.view());
        const auto cycle = arcos::config_sip_cycle(p.view());
        CHECK(full.has_value() == cycle.has_value());
        if (full && cycle) {
            CHECK(*cycle == full->sip_cycle);
            ++readable;
        }
    }
    CHECK(readable > 0);
    CHECK(readable < static_cast<int>(data.size()));
    CHECK_FALSE(arcos::config_sip_cycle(arcos::command_packet(arcos::command::pulse).view()));  // not a CONFIG
}

TEST_CASE("text formats in place as snprintf formats the whole") {
    borg::body::text<40> t;
    t.assign("cannot connect to ");
    t.append("UART0");
    t.append_format(": no answer to SYNC%d after %d tries", 2, 5);
    char whole[128];
    std::snprintf(whole, sizeof whole, "cannot connect to %s: no answer to SYNC%d after %d tries", "UART0", 2, 5);
    CHECK(t.view() == std::string(whole).substr(0, 40));  // cut at the capacity
    CHECK(t.size() == 40);
    t.append_format(" %.1f", 2.25);  // full: nothing more
    CHECK(t.size() == 40);

    borg::body::text<63> e;
    e.append_with([](char* out, std::size_t room) { return arcos::escape_text("P3DX-\x1b[2J", out, room, true); });
    CHECK(e.view() == "p3dx-\\x1B[2j");  // lower-cased, the escape's hex digits as written
    borg::body::text<8> small;
    small.append_with([](char* out, std::size_t room) { return arcos::escape_text("abcdefghijk", out, room); });
    CHECK(small.view() == "abcde...");
    std::string lowered = "Pioneer-AT";
    for (char& ch : lowered) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
    std::array<char, 32> a{}, b{};
    const auto na = arcos::escape_text("Pioneer-AT", a.data(), a.size(), true);
    const auto nb = arcos::escape_text(lowered, b.data(), b.size());
    CHECK(std::string(a.data(), na) == std::string(b.data(), nb));
}
