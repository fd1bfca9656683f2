// The stream decoder: every kind of bad input is dropped, counted, and
// followed by a good packet that still comes through; packets split or
// joined any way come out the same; the decoder never writes outside itself.
#include <algorithm>
#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include <doctest/doctest.h>

#include "arcos_test_util.hpp"
#include "borg/body/arcos/commands.hpp"
#include "borg/body/arcos/decoder.hpp"
#include "borg/select/random.hpp"

namespace arcos = borg::body::arcos;
using arcos_test::bytes;
using arcos_test::cat;
using arcos_test::collector;
using arcos_test::hex;
using arcos_test::of;

namespace {

const bytes pulse = hex("fa fb 03 00 00 00");
const bytes vel250 = hex("fa fb 06 0b 3b fa 00 05 3b");  // 0xFA in its data
const bytes rvel_neg10 = hex("fa fb 06 15 1b 0a 00 1f 1b");

struct run {
    arcos::decoder d;
    collector got;
    explicit run(arcos::type_set known = arcos::type_set::all()) : d(known) {}
    void feed(const bytes& b, borg::seconds t) { d.feed(b, t, got); }
};

/// The decoder runs in constant evaluation too.
constexpr int packets_in_constant_evaluation() {
    arcos::decoder d;
    int n = 0;
    const arcos::packet p[] = {arcos::cmd::vel(250), arcos::cmd::pulse()};
    for (const auto& one : p) d.feed(one.wire(), 0.0, [&](arcos::packet_view) { ++n; });
    return n;
}
static_assert(packets_in_constant_evaluation() == 2);

}  // namespace

TEST_CASE("decoder: two packets in one feed") {
    run r;
    r.feed(cat({pulse, vel250}), 0.0);
    REQUIRE(r.got.packets.size() == 2);
    CHECK(r.got.packets[0] == pulse);
    CHECK(r.got.packets[1] == vel250);
    CHECK(r.d.stats() == arcos::decoder_stats{.packets = 2});
    CHECK(r.d.buffered() == 0);
}

TEST_CASE("decoder: one packet split over many feeds") {
    SUBCASE("a byte at a time") {
        run r;
        borg::seconds t = 0;
        for (const auto b : vel250) {
            CHECK(r.got.packets.empty());
            r.d.feed(b, t, r.got);
            t += 0.01;
        }
        REQUIRE(r.got.packets.size() == 1);
        CHECK(r.got.packets[0] == vel250);
    }
    SUBCASE("uneven pieces, a pause of 90 ms inside") {
        run r;
        const bytes both = cat({rvel_neg10, vel250});
        r.feed(bytes(both.begin(), both.begin() + 2), 1.0);
        r.feed(bytes(both.begin() + 2, both.begin() + 7), 1.09);
        r.feed(bytes(both.begin() + 7, both.begin() + 11), 1.12);
        CHECK(r.got.packets.size() == 1);
        r.feed(bytes(both.begin() + 11, both.end()), 1.2);
        REQUIRE(r.got.packets.size() == 2);
        CHECK(r.got.packets[0] == rvel_neg10);
        CHECK(r.got.packets[1] == vel250);
        CHECK(r.d.stats().dropped() == 0);
    }
}

TEST_CASE("decoder: a 0xFA, or a whole packet, inside a body is data") {
    run r;
    // VEL 250 carries 0xFA as its low byte.
    r.feed(vel250, 0.0);
    // A packet whose data is the bytes of a PULSE packet.
    const auto inner = arcos::packet_writer{0x40}.bytes(pulse).finish();
    REQUIRE(inner);
    r.feed(of(*inner), 0.0);
    r.feed(pulse, 0.0);
    REQUIRE(r.got.packets.size() == 3);
    CHECK(r.got.packets[0] == vel250);
    CHECK(r.got.packets[1] == of(*inner));
    CHECK(r.got.packets[2] == pulse);
    CHECK(r.d.stats() == arcos::decoder_stats{.packets = 3});
}

TEST_CASE("decoder: junk before a header is skipped and counted (ARIA's WMS2 on serial)") {
    run r;
    const bytes wms2 = {'W', 'M', 'S', '2', '\r'};
    r.feed(cat({wms2, pulse}), 0.0);
    REQUIRE(r.got.packets.size() == 1);
    CHECK(r.got.packets[0] == pulse);
    CHECK(r.d.stats() == arcos::decoder_stats{.packets = 1, .skipped_bytes = 5});
    r.feed(hex("00 fb 11 fb"), 0.0);
    r.feed(vel250, 0.0);
    CHECK(r.got.packets.size() == 2);
    CHECK(r.d.stats().skipped_bytes == 9);
}

TEST_CASE("decoder: 0xFA not followed by 0xFB is junk; the hunt restarts at once") {
    run r;
    r.feed(cat({hex("fa 00"), pulse}), 0.0);
    r.feed(cat({hex("fa"), pulse}), 0.0);  // FA FA FB ...: the second FA starts the packet
    r.feed(cat({hex("fa fa fa"), vel250}), 0.0);
    REQUIRE(r.got.packets.size() == 3);
    CHECK(r.got.packets[2] == vel250);
    CHECK(r.d.stats() == arcos::decoder_stats{.packets = 3, .skipped_bytes = 2 + 1 + 3});
}

TEST_CASE("decoder: a header inside junk") {
    SUBCASE("its count swallows a real packet: the checksum fails and the real one is found") {
        run r;
        // FA FB 09 claims the 9 bytes of the VEL packet after it.
        r.feed(cat({hex("fa fb 09"), vel250, pulse}), 0.0);
        REQUIRE(r.got.packets.size() == 2);
        CHECK(r.got.packets[0] == vel250);
        CHECK(r.got.packets[1] == pulse);
        CHECK(r.d.stats() == arcos::decoder_stats{.packets = 2, .bad_checksum = 1});
    }
    SUBCASE("its count runs past the bytes that come: given up after the timeout, the packet in it delivered") {
        run r;
        r.feed(cat({hex("31 fa fb 40 77"), vel250}), 0.0);  // FA FB 40: 64 bytes that never come
        CHECK(r.got.packets.empty());
        CHECK(r.d.receiving());
        r.d.poll(0.05, r.got);  // not yet
        CHECK(r.got.packets.empty());
        r.d.poll(0.2, r.got);
        REQUIRE(r.got.packets.size() == 1);
        CHECK(r.got.packets[0] == vel250);
        CHECK(r.d.stats() == arcos::decoder_stats{.packets = 1, .truncated = 1, .skipped_bytes = 1});
        r.feed(pulse, 0.3);
        CHECK(r.got.packets.size() == 2);
    }
}

TEST_CASE("decoder: a bad checksum is dropped, counted, and the next packet comes through") {
    run r;
    auto bad = vel250;
    bad[5] = 0xFB;  // data changed, checksum not
    r.feed(cat({bad, rvel_neg10}), 0.0);
    REQUIRE(r.got.packets.size() == 1);
    CHECK(r.got.packets[0] == rvel_neg10);
    CHECK(r.d.stats() == arcos::decoder_stats{.packets = 1, .bad_checksum = 1});

    auto bad_sum = pulse;
    bad_sum[5] = 0x01;
    r.feed(bad_sum, 0.0);
    r.feed(pulse, 0.0);
    CHECK(r.got.packets.size() == 2);
    CHECK(r.d.stats().bad_checksum == 2);
}

TEST_CASE("decoder: a count under 3 is dropped and counted") {
    run r;
    r.feed(cat({hex("fa fb 00"), pulse, hex("fa fb 01"), hex("fa fb 02"), vel250}), 0.0);
    REQUIRE(r.got.packets.size() == 2);
    CHECK(r.got.packets[0] == pulse);
    CHECK(r.got.packets[1] == vel250);
    CHECK(r.d.stats() == arcos::decoder_stats{.packets = 2, .bad_length = 3});
}

TEST_CASE("decoder: a body that stops for more than 100 ms is given up") {
    SUBCASE("noticed when the next bytes come") {
        run r;
        r.feed(hex("fa fb 06 0b 3b"), 0.0);
        r.feed(pulse, 0.15);
        REQUIRE(r.got.packets.size() == 1);
        CHECK(r.got.packets[0] == pulse);
        CHECK(r.d.stats() == arcos::decoder_stats{.packets = 1, .truncated = 1});
    }
    SUBCASE("noticed by poll") {
        run r;
        r.feed(hex("fa fb 06 0b"), 0.0);
        r.d.poll(0.101, r.got);
        CHECK(r.d.stats().truncated == 1);
        CHECK(r.d.buffered() == 0);
        r.feed(vel250, 5.0);
        CHECK(r.got.packets.size() == 1);
    }
    SUBCASE("the clock counts from the last byte, not the first") {
        run r;
        borg::seconds t = 0;
        for (const auto b : vel250) {
            r.d.feed(b, t, r.got);
            t += 0.08;  // 80 ms between bytes, 640 ms for the packet
        }
        CHECK(r.got.packets.size() == 1);
        CHECK(r.d.stats().truncated == 0);
    }
    SUBCASE("a lone 0xFA long ago is junk, not a packet") {
        run r;
        r.feed(hex("fa"), 0.0);
        r.feed(cat({hex("fb 03 00 00 00"), pulse}), 1.0);
        REQUIRE(r.got.packets.size() == 1);
        CHECK(r.d.stats() == arcos::decoder_stats{.packets = 1, .skipped_bytes = 1 + 5});
    }
    SUBCASE("a custom timeout") {
        arcos::decoder d{arcos::type_set::all(), 1.0};
        collector got;
        d.feed(hex("fa fb 06 0b 3b"), 0.0, got);
        d.feed(hex("fa 00 05 3b"), 0.9, got);
        CHECK(got.packets.size() == 1);
    }
}

TEST_CASE("decoder: a good packet of an unknown type is dropped whole and counted") {
    run r{arcos::client_packet_types()};
    const auto odd = arcos::packet_writer{0x55}.bytes(pulse).finish();  // holds a PULSE in its data
    REQUIRE(odd);
    const auto sip_like = arcos::packet_writer{0x32}.u16(1).finish();
    REQUIRE(sip_like);
    r.feed(cat({of(*odd), of(*sip_like)}), 0.0);
    REQUIRE(r.got.packets.size() == 1);
    CHECK(r.got.packets[0] == of(*sip_like));
    CHECK(r.d.stats() == arcos::decoder_stats{.packets = 1, .unknown_type = 1});

    r.d.set_known_types(arcos::type_set{}.add(0x55));
    r.feed(cat({of(*odd), of(*sip_like)}), 0.0);
    CHECK(r.got.packets.size() == 2);
    CHECK(r.d.stats().unknown_type == 2);
}

TEST_CASE("type_set") {
    constexpr auto s = arcos::type_set{}.add(0).add_range(0x30, 0x3F).add(255);
    static_assert(s.contains(0) && s.contains(0x33) && s.contains(255));
    static_assert(!s.contains(1) && !s.contains(0x40) && !s.contains(0x2F));
    static_assert(arcos::type_set::all().contains(0x99));
    static_assert(arcos::client_packet_types().contains(0x32) && arcos::client_packet_types().contains(0x20));
    static_assert(!arcos::client_packet_types().contains(0x0B));
    auto t = arcos::type_set::all();
    t.remove(7);
    CHECK_FALSE(t.contains(7));
    CHECK(t.contains(8));
}

TEST_CASE("decoder: the stream fed whole, byte by byte or in random pieces decodes the same") {
    borg::select::splitmix64 rng{42};
    bytes stream;
    for (int i = 0; i != 400; ++i) {
        // Bytes biased towards headers and small counts, so every path runs.
        const auto roll = rng.below(10);
        if (roll < 3) {
            stream.push_back(0xFA);
        } else if (roll < 5) {
            stream.push_back(0xFB);
        } else if (roll < 7) {
            stream.push_back(static_cast<std::uint8_t>(rng.below(8)));
        } else if (roll < 8) {
            const auto& p = rng.below(2) ? vel250 : pulse;
            stream.insert(stream.end(), p.begin(), p.end());
        } else {
            stream.push_back(static_cast<std::uint8_t>(rng.below(256)));
        }
    }
    run whole, single, pieces;
    whole.feed(stream, 0.0);
    for (const auto b : stream) single.d.feed(b, 0.0, single.got);
    for (std::size_t at = 0; at < stream.size();) {
        const std::size_t n = std::min<std::size_t>(stream.size() - at, rng.below(40));
        pieces.feed(bytes(stream.begin() + static_cast<std::ptrdiff_t>(at),
                          stream.begin() + static_cast<std::ptrdiff_t>(at + n)),
                    0.0);
        at += n;
    }
    CHECK(whole.got.packets.size() > 10);
    CHECK(whole.got.packets == single.got.packets);
    CHECK(whole.got.packets == pieces.got.packets);
    CHECK(whole.d.stats() == single.d.stats());
    CHECK(whole.d.stats() == pieces.d.stats());
    CHECK(whole.d.stats().dropped() > 0);
}

TEST_CASE("decoder: long packets, damaged and among headers, fed whole (more than the buffer at once) or byte by byte") {
    borg::select::splitmix64 rng{99};
    bytes stream;
    for (int i = 0; i != 300; ++i) {
        arcos::packet_writer w{static_cast<std::uint8_t>(rng.below(256)), 255};
        const auto len = rng.below(253);
        for (std::uint64_t k = 0; k != len; ++k) w.u8(static_cast<std::uint8_t>(rng.below(256)));
        auto p = of(*w.finish());
        if (rng.below(3) == 0) p[rng.below(p.size())] = rng.below(2) ? 0xFA : static_cast<std::uint8_t>(rng.below(256));
        if (rng.below(4) == 0) p.resize(rng.below(p.size()));  // cut short
        stream.insert(stream.end(), p.begin(), p.end());
        if (rng.below(3) == 0) stream.push_back(0xFA);
    }
    run whole, single;
    whole.feed(stream, 0.0);
    for (const auto b : stream) single.d.feed(b, 0.0, single.got);
    whole.d.poll(1.0, whole.got);
    single.d.poll(1.0, single.got);
    CHECK(whole.got.packets.size() > 100);
    CHECK(whole.got.packets == single.got.packets);
    CHECK(whole.d.stats() == single.d.stats());
    CHECK(whole.d.stats().bad_checksum > 0);
}

TEST_CASE("decoder: good packets among junk without 0xFA all come through, the junk counted exactly") {
    borg::select::splitmix64 rng{7};
    bytes stream;
    std::vector<bytes> sent;
    std::uint64_t junk = 0;
    for (int i = 0; i != 300; ++i) {
        const auto n = rng.below(6);
        for (std::uint64_t k = 0; k != n; ++k) {
            stream.push_back(static_cast<std::uint8_t>(rng.below(0xFA)));  // anything but 0xFA..0xFF
            ++junk;
        }
        arcos::packet_writer w{static_cast<std::uint8_t>(rng.below(256)), 255};
        const auto len = rng.below(253);
        for (std::uint64_t k = 0; k != len; ++k) w.u8(static_cast<std::uint8_t>(rng.below(256)));
        const auto p = w.finish();
        REQUIRE(p);
        sent.push_back(of(*p));
        stream.insert(stream.end(), sent.back().begin(), sent.back().end());
    }
    run r;
    r.feed(stream, 0.0);
    CHECK(r.got.packets == sent);
    CHECK(r.d.stats() == arcos::decoder_stats{.packets = 300, .skipped_bytes = junk});
}

TEST_CASE("decoder: after random damage every intact packet is still found") {
    borg::select::splitmix64 rng{2024};
    bytes stream;
    std::vector<bytes> intact;
    for (int i = 0; i != 500; ++i) {
        arcos::packet_writer w{0x32};
        const auto len = rng.below(60);
        for (std::uint64_t k = 0; k != len; ++k) w.u8(static_cast<std::uint8_t>(rng.below(256)));
        auto p = of(*w.finish());
        if (rng.below(4) == 0) {
            p[rng.below(p.size())] ^= static_cast<std::uint8_t>(1 + rng.below(255));  // some byte changed
        } else {
            intact.push_back(p);
        }
        stream.insert(stream.end(), p.begin(), p.end());
    }
    run r;
    r.feed(stream, 0.0);
    r.d.poll(1.0, r.got);  // a damaged count at the very end
    CHECK(intact.size() < 450);
    CHECK(r.got.packets == intact);
}

namespace {

/// A decoder between two guard areas.
struct guarded {
    std::array<std::uint8_t, 256> before{};
    arcos::decoder d;
    std::array<std::uint8_t, 256> after{};
};

}  // namespace

TEST_CASE("decoder: never writes outside itself, whatever comes") {
    auto g = std::make_unique<guarded>();  // on the heap: ASan sees past its end
    g->before.fill(0xA5);
    g->after.fill(0x5A);
    borg::select::splitmix64 rng{99};
    std::size_t delivered = 0;
    bool all_good = true;
    borg::seconds t = 0;
    for (int round = 0; round != 20000; ++round) {
        std::array<std::uint8_t, 64> chunk{};
        const std::size_t n = rng.below(chunk.size() + 1);
        for (std::size_t i = 0; i != n; ++i) {
            const auto roll = rng.below(8);
            chunk[i] = roll < 2 ? 0xFA : roll < 3 ? 0xFB : static_cast<std::uint8_t>(rng.below(256));
        }
        t += rng.below(4) == 0 ? 0.2 : 0.001;
        g->d.feed(std::span{chunk.data(), n}, t, [&](arcos::packet_view p) {
            ++delivered;
            all_good = all_good && p.size() <= arcos::max_packet_size &&
                       arcos::packet_view::from_wire(p.wire()).has_value();
        });
        REQUIRE(g->d.buffered() < arcos::max_packet_size);
    }
    CHECK(all_good);
    CHECK(std::all_of(g->before.begin(), g->before.end(), [](auto b) { return b == 0xA5; }));
    CHECK(std::all_of(g->after.begin(), g->after.end(), [](auto b) { return b == 0x5A; }));
    CHECK(delivered == g->d.stats().packets);

    // The longest packet, byte by byte.
    arcos::packet_writer w{0x40, 255};
    for (int i = 0; i != 252; ++i) w.u8(0xFA);
    const auto longest = of(*w.finish());
    g->d.reset();
    collector got;
    for (const auto b : longest) g->d.feed(b, t, got);
    REQUIRE(got.packets.size() == 1);
    CHECK(got.packets[0] == longest);
    // A header claiming 255 bytes, then 255 more 0xFA: held, then given up.
    g->d.feed(hex("fa fb ff"), t, got);
    for (int i = 0; i != 254; ++i) g->d.feed(0xFA, t, got);
    CHECK(g->d.buffered() == 257);
    g->d.feed(0x00, t, got);  // the 258th byte: the checksum is wrong
    CHECK(g->d.buffered() < arcos::max_packet_size);
    CHECK(std::all_of(g->after.begin(), g->after.end(), [](auto b) { return b == 0x5A; }));
}

TEST_CASE("decoder: reset forgets a partial packet, keeps the counts") {
    run r;
    r.feed(cat({hex("01"), hex("fa fb 06 0b")}), 0.0);
    CHECK(r.d.receiving());
    r.d.reset();
    CHECK(r.d.buffered() == 0);
    r.feed(pulse, 0.0);
    CHECK(r.got.packets.size() == 1);
    CHECK(r.d.stats().skipped_bytes == 1);
    r.d.reset_stats();
    CHECK(r.d.stats() == arcos::decoder_stats{});
}
