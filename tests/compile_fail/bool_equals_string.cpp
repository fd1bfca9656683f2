// `==` between a bool and a string.
#include "schema.hpp"

using namespace cf;

// expect: borg condition: '==' and '!=' compare a number with a number, or two values of one type
#ifdef BORG_EXPECT_FAILURE
constexpr auto c = mem::holding == "cup";
#else
constexpr auto c = mem::label == "cup";
#endif

int main() { return c.lhs.is_condition_node ? 0 : 1; }
