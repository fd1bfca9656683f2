// borg/fixed_string.hpp - a string literal usable as a template argument.
#pragma once

#include <cstddef>
#include <string_view>

namespace borg {

/// A compile-time string: `borg::fixed_string{"grab"}` or, as a template
/// argument, `child<"grab">`. Holds N characters plus the terminating NUL.
template <std::size_t N>
struct fixed_string {
    char chars[N + 1]{};

    constexpr fixed_string() = default;
    constexpr fixed_string(const char (&text)[N + 1]) noexcept {
        for (std::size_t i = 0; i != N + 1; ++i) chars[i] = text[i];
    }

    [[nodiscard]] static constexpr std::size_t size() noexcept { return N; }
    [[nodiscard]] constexpr std::string_view view() const noexcept { return {chars, N}; }
    constexpr operator std::string_view() const noexcept { return view(); }

    template <std::size_t M>
    [[nodiscard]] constexpr bool operator==(const fixed_string<M>& other) const noexcept {
        return view() == other.view();
    }
};

template <std::size_t M>
fixed_string(const char (&)[M]) -> fixed_string<M - 1>;

}  // namespace borg
