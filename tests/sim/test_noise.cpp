// byte_noise, the line-noise corruptor of pioneer-sim's --noise and
// --noise-in: the fraction replaced, determinism for a seed whatever the
// pieces, the ends of the range, and that the ARCOS decoder downstream
// counts what it breaks.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include <doctest/doctest.h>

#include "borg/body/arcos/commands.hpp"
#include "borg/body/arcos/decoder.hpp"
#include "borg/sim/noise.hpp"

namespace arcos = borg::body::arcos;
using borg::sim::byte_noise;

namespace {

std::vector<std::uint8_t> pattern(std::size_t n) {
    std::vector<std::uint8_t> v(n);
    for (std::size_t i = 0; i != n; ++i) v[i] = static_cast<std::uint8_t>(i * 7 + 3);
    return v;
}

std::size_t differences(const std::vector<std::uint8_t>& a, const std::vector<std::uint8_t>& b) {
    std::size_t n = 0;
    for (std::size_t i = 0; i != a.size(); ++i) n += a[i] != b[i] ? 1 : 0;
    return n;
}

}  // namespace

TEST_CASE("noise: about the fraction asked is replaced, and corrupted() counts the changes") {
    const auto clean = pattern(100'000);
    for (const double f : {0.001, 0.01, 0.1, 0.5}) {
        CAPTURE(f);
        byte_noise n{f, 42};
        auto v = clean;
        n.apply(v.data(), v.size());
        const auto changed = differences(clean, v);
        CHECK(n.seen() == v.size());
        CHECK(n.corrupted() == changed);
        const double expected = f * 255.0 / 256.0 * static_cast<double>(v.size());
        // Binomial: within 5 standard deviations (and at least 10 bytes).
        const double slack = 5.0 * std::sqrt(expected) + 10.0;
        CHECK(static_cast<double>(changed) > expected - slack);
        CHECK(static_cast<double>(changed) < expected + slack);
    }
}

TEST_CASE("noise: 0 leaves the bytes alone, 1 replaces them all; outside 0..1 is not a fraction") {
    const auto clean = pattern(4096);
    byte_noise off{0.0, 1};
    auto v = clean;
    off.apply(v.data(), v.size());
    CHECK(v == clean);
    CHECK_FALSE(off.enabled());
    byte_noise all{1.0, 1};
    all.apply(v.data(), v.size());
    CHECK(differences(clean, v) > 4000);  // each replaced; one in 256 keeps its value by chance
    CHECK(byte_noise::valid_fraction(0.0));
    CHECK(byte_noise::valid_fraction(1.0));
    CHECK_FALSE(byte_noise::valid_fraction(-0.01));
    CHECK_FALSE(byte_noise::valid_fraction(1.01));
    CHECK_FALSE(byte_noise::valid_fraction(std::nan("")));
    CHECK(byte_noise{7.0, 1}.fraction() == 1.0);   // clamped
    CHECK(byte_noise{-3.0, 1}.fraction() == 0.0);
    CHECK(byte_noise{std::nan(""), 1}.fraction() == 0.0);
    all.apply(nullptr, 10);  // nothing happens
}

TEST_CASE("noise: the same seed gives the same bytes, in one piece or many; another seed others") {
    const auto clean = pattern(10'000);
    byte_noise a{0.05, 9};
    byte_noise b{0.05, 9};
    byte_noise c{0.05, 10};
    auto va = clean;
    auto vb = clean;
    auto vc = clean;
    a.apply(va.data(), va.size());
    for (std::size_t at = 0, step = 1; at < vb.size(); at += step, step = step % 13 + 1) {
        b.apply(vb.data() + at, std::min(step, vb.size() - at));
    }
    c.apply(vc.data(), vc.size());
    CHECK(va == vb);
    CHECK(va != vc);
    // reseed(): the sequence starts again.
    auto again = clean;
    a.reseed();
    CHECK(a.corrupted() == 0);
    a.apply(again.data(), again.size());
    CHECK(again == va);
}

TEST_CASE("noise: corrupted packets are dropped by the decoder and counted") {
    std::vector<std::uint8_t> stream;
    for (int i = 0; i != 500; ++i) {
        const auto p = arcos::cmd::vel(static_cast<std::int16_t>(i));
        stream.insert(stream.end(), p.wire().begin(), p.wire().end());
    }
    byte_noise n{0.02, 5};
    n.apply(stream.data(), stream.size());
    arcos::decoder d;
    std::size_t got = 0;
    d.feed(arcos::byte_span{stream.data(), stream.size()}, 0.0, [&](arcos::packet_view) { ++got; });
    d.poll(10.0, [&](arcos::packet_view) { ++got; });
    MESSAGE(got, " of 500 packets decoded; ", d.stats().dropped(), " dropped, ", d.stats().skipped_bytes,
            " bytes skipped");
    CHECK(got < 500);
    CHECK(got > 250);  // 2 % of 8-byte packets: about 85 % intact
    CHECK(d.stats().dropped() + d.stats().skipped_bytes > 0);
}
