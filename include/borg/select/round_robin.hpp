// borg/select/round_robin.hpp - each implementation in turn (for tests and baselines).
#pragma once

#include <cstddef>

#include "borg/select/outcome.hpp"

namespace borg::select {

template <std::size_t N>
class round_robin {
    static_assert(N > 0);

public:
    constexpr std::size_t choose() noexcept {
        const std::size_t c = next_;
        next_ = (next_ + 1) % N;
        return c;
    }
    constexpr void record(std::size_t, const outcome&) noexcept {}

private:
    std::size_t next_ = 0;
};

}  // namespace borg::select
