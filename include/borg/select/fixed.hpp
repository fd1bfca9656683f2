// borg/select/fixed.hpp - always the same implementation (for tests).
#pragma once

#include <cstddef>

#include "borg/select/outcome.hpp"

namespace borg::select {

template <std::size_t N>
class fixed {
    static_assert(N > 0);

public:
    constexpr std::size_t choose() noexcept { return choice_; }
    constexpr void record(std::size_t, const outcome&) noexcept {}
    /// Chooses implementation i from now on; false (and no change) if there is none.
    constexpr bool set_choice(std::size_t i) noexcept {
        if (i >= N) return false;
        choice_ = i;
        return true;
    }
    [[nodiscard]] constexpr std::size_t choice() const noexcept { return choice_; }

private:
    std::size_t choice_ = 0;
};

}  // namespace borg::select
