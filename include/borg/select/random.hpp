// borg/select/random.hpp - a small seedable PRNG (SplitMix64) for selectors:
// deterministic for a given seed, no allocation, no global state.
#pragma once

#include <cstdint>

namespace borg::select {

class splitmix64 {
public:
    constexpr explicit splitmix64(std::uint64_t seed = 0x9E3779B97F4A7C15ull) noexcept : state_(seed) {}

    constexpr std::uint64_t next() noexcept {
        std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
        z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
        z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
        return z ^ (z >> 31);
    }
    /// Uniform in [0, 1).
    constexpr double uniform() noexcept { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
    /// Uniform in [0, n), n > 0.
    constexpr std::uint64_t below(std::uint64_t n) noexcept {
        // Lemire's nearly divisionless method would be faster; rejection keeps it unbiased and simple.
        const std::uint64_t limit = UINT64_MAX - UINT64_MAX % n;
        std::uint64_t x = next();
        while (x >= limit) x = next();
        return x % n;
    }
    constexpr void seed(std::uint64_t s) noexcept { state_ = s; }

private:
    std::uint64_t state_;
};

}  // namespace borg::select
