// Framing and checksum: the packets worked out by hand (and seen on the
// wire between ARIA and a server), the odd-length rule, the writer's
// limits and refusals, the reader's bounds.
#include <array>
#include <cstdint>

#include <doctest/doctest.h>

#include "arcos_test_util.hpp"
#include "borg/body/arcos/commands.hpp"
#include "borg/body/arcos/packet.hpp"

namespace arcos = borg::body::arcos;
using arcos_test::hex;
using arcos_test::of;

namespace {

// Checksums worked out by hand: pairs as big-endian words, summed mod 2^16.
//   PULSE  body 00          -> one odd byte: 0 ^ 00           = 0x0000
//   CLOSE  body 02          -> 0 ^ 02                         = 0x0002
//   ENABLE body 04 3B 01 00 -> 0x043B + 0x0100                = 0x053B
//   VEL    body 0B 3B FA 00 -> 0x0B3B + 0xFA00 = 0x1053B      -> 0x053B
//   RVEL   body 15 1B 0A 00 -> 0x151B + 0x0A00                = 0x1F1B
constexpr std::array<std::uint8_t, 1> pulse_body{0x00};
constexpr std::array<std::uint8_t, 4> vel_body{0x0B, 0x3B, 0xFA, 0x00};
static_assert(arcos::checksum(pulse_body) == 0x0000);
static_assert(arcos::checksum(vel_body) == 0x053B);

// The builders are constant expressions.
static_assert(arcos::cmd::pulse().size() == 6);
static_assert(arcos::cmd::vel(250).wire()[5] == 0xFA);

}  // namespace

TEST_CASE("checksum: the hand-computed packets") {
    CHECK(of(arcos::cmd::pulse()) == hex("fa fb 03 00 00 00"));
    CHECK(of(arcos::cmd::close()) == hex("fa fb 03 02 00 02"));
    CHECK(of(arcos::cmd::enable(true)) == hex("fa fb 06 04 3b 01 00 05 3b"));
    CHECK(of(arcos::cmd::vel(250)) == hex("fa fb 06 0b 3b fa 00 05 3b"));
    CHECK(of(arcos::cmd::rvel(-10)) == hex("fa fb 06 15 1b 0a 00 1f 1b"));
}

TEST_CASE("checksum: pairs are big-endian words, the carry out of bit 15 is dropped") {
    const auto b = hex("ff ff 00 01");  // 0xFFFF + 0x0001 = 0x10000 -> 0x0000
    CHECK(arcos::checksum(b) == 0x0000);
    const auto c = hex("12 34 56 78");  // 0x1234 + 0x5678
    CHECK(arcos::checksum(c) == 0x68AC);
    CHECK(arcos::checksum({}) == 0);
}

TEST_CASE("checksum: an odd last byte is XORed into the low byte, not added") {
    // 0x1234 + 0x5678 = 0x68AC, then ^ 0xFF = 0x6853 (adding would give 0x69AB).
    CHECK(arcos::checksum(hex("12 34 56 78 ff")) == 0x6853);
    // 0xFFFF ^ 0x01 = 0xFFFE (adding would carry to 0x0000).
    CHECK(arcos::checksum(hex("ff ff 01")) == 0xFFFE);
    // A single byte: the checksum is that byte.
    CHECK(arcos::checksum(hex("a5")) == 0x00A5);
    // Odd-length packet on the wire: type 0x20, data 61 62 -> 0x2061 ^ 0x62 = 0x2003.
    const auto p = arcos::packet_writer{0x20}.chars("ab").finish();
    REQUIRE(p);
    CHECK(of(*p) == hex("fa fb 05 20 61 62 20 03"));
}

TEST_CASE("packet_view::from_wire accepts exactly one well-formed packet") {
    const auto good = hex("fa fb 06 0b 3b fa 00 05 3b");
    const auto v = arcos::packet_view::from_wire(good);
    REQUIRE(v);
    CHECK(v->type() == 0x0B);
    CHECK(v->count() == 6);
    CHECK(of(v->data()) == hex("3b fa 00"));
    CHECK(of(v->body()) == hex("0b 3b fa 00"));

    auto bad = good;
    bad[7] ^= 1;  // checksum
    CHECK_FALSE(arcos::packet_view::from_wire(bad));
    bad = good;
    bad[5] ^= 1;  // data
    CHECK_FALSE(arcos::packet_view::from_wire(bad));
    bad = good;
    bad[0] = 0xFB;  // header
    CHECK_FALSE(arcos::packet_view::from_wire(bad));
    bad = good;
    bad.push_back(0);  // trailing byte: the count no longer matches
    CHECK_FALSE(arcos::packet_view::from_wire(bad));
    CHECK_FALSE(arcos::packet_view::from_wire(hex("fa fb 02 00 00")));  // count < 3
    CHECK_FALSE(arcos::packet_view::from_wire(hex("fa fb 03 00 00")));  // short
    CHECK_FALSE(arcos::packet_view::from_wire({}));
}

TEST_CASE("packet_writer: little-endian fields, the count and the checksum") {
    const auto p = arcos::packet_writer{0x90}.i32(-2).u32(0x01020304).u16(0xBEEF).i16(-300).u8(7).i8(-1).finish();
    REQUIRE(p);
    const auto w = of(*p);
    CHECK(w.size() == 3 + 1 + 4 + 4 + 2 + 2 + 1 + 1 + 2);
    CHECK(w[2] == w.size() - 3);
    CHECK(arcos_test::bytes(w.begin() + 3, w.end() - 2) ==
          hex("90 fe ff ff ff 04 03 02 01 ef be d4 fe 07 ff"));
    arcos::packet_reader r{p->view()};
    CHECK(r.i32() == -2);
    CHECK(r.u32() == 0x01020304u);
    CHECK(r.u16() == 0xBEEF);
    CHECK(r.i16() == -300);
    CHECK(r.u8() == 7);
    CHECK(r.i8() == -1);
    CHECK(r.empty());
    CHECK_FALSE(r.overrun());
}

TEST_CASE("packet_writer: integer arguments as sign byte and magnitude") {
    const auto enc = [](std::int32_t v) {
        const auto p = arcos::packet_writer{0x0B}.arg_int(v).finish();
        REQUIRE(p);
        return arcos_test::bytes(p->wire().begin() + 4, p->wire().end() - 2);
    };
    CHECK(enc(0) == hex("3b 00 00"));
    CHECK(enc(1) == hex("3b 01 00"));
    CHECK(enc(-1) == hex("1b 01 00"));
    CHECK(enc(32767) == hex("3b ff 7f"));
    CHECK(enc(-32768) == hex("1b 00 80"));
    CHECK(enc(65535) == hex("3b ff ff"));
    CHECK(enc(-65535) == hex("1b ff ff"));
    CHECK_FALSE(arcos::packet_writer{0x0B}.arg_int(65536).finish());
    CHECK_FALSE(arcos::packet_writer{0x0B}.arg_int(-65536).finish());
}

TEST_CASE("packet_writer: string arguments, with and without ARIA's extra NUL") {
    const auto plain = arcos::packet_writer{0x03}.arg_string("ab").finish();
    REQUIRE(plain);
    CHECK(arcos_test::bytes(plain->wire().begin() + 3, plain->wire().end() - 2) == hex("03 2b 02 61 62"));
    const auto nul = arcos::packet_writer{0x03}.arg_string("ab", true).finish();
    REQUIRE(nul);
    CHECK(arcos_test::bytes(nul->wire().begin() + 3, nul->wire().end() - 2) == hex("03 2b 02 61 62 00"));
}

TEST_CASE("packet_writer: N stays within the limit; a field that does not fit is refused whole") {
    arcos::packet_writer w{0x40};  // default limit 200
    CHECK(w.count() == 3);
    CHECK(w.room() == 197);
    for (int i = 0; i != 98; ++i) w.u16(static_cast<std::uint16_t>(i));
    CHECK(w.room() == 1);
    w.u8(1);
    CHECK(w.ok());
    REQUIRE(w.finish());
    CHECK(w.finish()->wire()[2] == 200);
    CHECK(w.finish()->size() == 203);
    w.u8(2);  // one too many
    CHECK_FALSE(w.ok());
    CHECK_FALSE(w.finish());

    arcos::packet_writer big{0x40, 255};  // the most a count byte can say
    for (int i = 0; i != 252; ++i) big.u8(0xFA);
    REQUIRE(big.finish());
    CHECK(big.finish()->size() == arcos::max_packet_size);
    CHECK(arcos::packet_view::from_wire(big.finish()->wire()));
    big.u8(0);
    CHECK_FALSE(big.finish());

    arcos::packet_writer over{0x40, 1000};  // a limit past 255 is 255
    CHECK(over.room() == 252);

    arcos::packet_writer half{0x40, 6};
    half.u16(1).u16(2);  // the second does not fit: nothing of it is written
    CHECK_FALSE(half.ok());
}

TEST_CASE("packet_writer: a NUL-terminated string that holds a NUL is refused") {
    using namespace std::string_view_literals;
    CHECK_FALSE(arcos::packet_writer{0x02}.cstring("a\0b"sv).finish());
    CHECK(arcos::packet_writer{0x02}.cstring("").finish());
}

TEST_CASE("packet_reader: reads past the end give 0 and set overrun") {
    const auto d = hex("01 02 03");
    arcos::packet_reader r{d};
    CHECK(r.has(3));
    CHECK_FALSE(r.has(4));
    CHECK(r.u16() == 0x0201);
    CHECK(r.remaining() == 1);
    CHECK(r.u16() == 0);  // only one byte left
    CHECK(r.overrun());
    CHECK(r.empty());
    CHECK(r.u8() == 0);
    CHECK(r.bytes(5).empty());
}

TEST_CASE("packet_reader: NUL-terminated strings") {
    const auto d = hex("41 4d 00 00 42");  // "AM", "", then "B" without its NUL
    arcos::packet_reader r{d};
    CHECK(r.cstring() == "AM");
    CHECK(r.cstring().empty());
    CHECK_FALSE(r.overrun());
    CHECK(r.cstring() == "B");
    CHECK(r.overrun());
    CHECK(r.empty());
}

TEST_CASE("packet: copies compare by their bytes") {
    const arcos::packet a = arcos::cmd::vel(250);
    const arcos::packet b{a.view()};
    CHECK(a == b);
    CHECK_FALSE(a == arcos::cmd::vel(251));
    CHECK(arcos::packet{}.empty());
}
