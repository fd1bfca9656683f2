// A memory key whose freshness is not a positive, finite number of seconds
// (borg-gen refuses one; a hand-written schema must not have one either).
#include <borg/memory.hpp>

#include <limits>
#include <string_view>

struct seen {
    static constexpr std::string_view name = "seen";
    using type = bool;
// expect: borg memory: every memory key's freshness must be a positive, finite number of seconds
#ifdef BORG_EXPECT_FAILURE
    static constexpr double freshness = std::numeric_limits<double>::infinity();
#else
    static constexpr double freshness = 0.5;
#endif
    static constexpr std::size_t index = 0;
};
struct schema {
    using keys = borg::type_list<seen>;
};

int main() {
    borg::memory<schema> m;
    m.write<seen>(true, 0.0);
    return m.value<seen>().value_or(false) ? 0 : 1;
}
