// borg/sim/noise.hpp - a line that corrupts bytes: each byte is replaced by a
// random byte with a given probability, deterministically for a seed.
//
//   borg::sim::byte_noise noise{0.01, 7};     // about 1 byte in 100, seed 7
//   noise.apply(buf, n);                       // in place, before the bytes go on
//   noise.corrupted();                         // bytes replaced so far
//
// The replacement is drawn from all 256 values, so a replaced byte keeps
// its value one time in 256 (corrupted() counts the bytes that changed).
// The same seed, fraction and bytes in the same pieces or in others give
// the same result: one draw per byte, in order; reseed() starts the
// sequence again. A fraction of 0 leaves every byte alone, 1 replaces
// every byte; a fraction outside 0..1 (or NaN) is clamped to it, so a
// caller that must refuse such values checks valid_fraction() first.
//
// No allocation, no exceptions, no system calls.
#pragma once

#include <cstddef>
#include <cstdint>

namespace borg::sim {

class byte_noise {
public:
    byte_noise() noexcept = default;
    byte_noise(double fraction, std::uint64_t seed) noexcept : seed_(seed), state_(seed) { set_fraction(fraction); }

    /// Whether `f` is a probability (0 to 1, not NaN).
    [[nodiscard]] static constexpr bool valid_fraction(double f) noexcept { return f >= 0.0 && f <= 1.0; }

    void set_fraction(double f) noexcept { fraction_ = valid_fraction(f) ? f : (f > 1.0 ? 1.0 : 0.0); }
    [[nodiscard]] double fraction() const noexcept { return fraction_; }
    [[nodiscard]] bool enabled() const noexcept { return fraction_ > 0.0; }
    [[nodiscard]] std::uint64_t seed() const noexcept { return seed_; }

    /// Starts the sequence of draws again from the seed (and the counts at 0).
    void reseed() noexcept {
        state_ = seed_;
        seen_ = 0;
        corrupted_ = 0;
    }

    /// Corrupts n bytes in place.
    void apply(std::uint8_t* data, std::size_t n) noexcept {
        if (!enabled() || data == nullptr) return;
        for (std::size_t i = 0; i != n; ++i) {
            const std::uint64_t r = next();
            // The top 53 bits as a number in [0, 1); the low byte is the replacement.
            const double u = static_cast<double>(r >> 11) * 0x1.0p-53;
            ++seen_;
            if (u < fraction_) {
                const auto b = static_cast<std::uint8_t>(r & 0xFF);
                if (b != data[i]) ++corrupted_;
                data[i] = b;
            }
        }
    }

    /// Bytes passed through apply() since the seed.
    [[nodiscard]] std::uint64_t seen() const noexcept { return seen_; }
    /// Bytes whose value changed.
    [[nodiscard]] std::uint64_t corrupted() const noexcept { return corrupted_; }

private:
    // splitmix64: a full-period 64-bit generator, good enough for noise.
    std::uint64_t next() noexcept {
        std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
        z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
        z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
        return z ^ (z >> 31);
    }

    double fraction_ = 0.0;
    std::uint64_t seed_ = 1;
    std::uint64_t state_ = 1;
    std::uint64_t seen_ = 0;
    std::uint64_t corrupted_ = 0;
};

}  // namespace borg::sim
