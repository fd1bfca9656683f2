// `==` between an enumeration and an integer.
#include <cstdint>

#include "schema.hpp"

using namespace cf;

enum class colour : std::uint8_t { red, green };

struct colour_key {
    static constexpr std::string_view name = "cup.colour";
    using type = colour;
    static constexpr double freshness = 1.0;
    static constexpr std::size_t index = 3;
};

// expect: borg condition: '==' and '!=' compare a number with a number, or two values of one type
#ifdef BORG_EXPECT_FAILURE
constexpr auto c = borg::key<colour_key> == 0;
#else
constexpr auto c = borg::key<colour_key> == colour::red;
#endif

int main() { return c.lhs.is_condition_node ? 0 : 1; }
