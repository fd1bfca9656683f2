// `+` on a string.
#include "schema.hpp"

using namespace cf;

// expect: borg condition: '+', '-', '*' and '/' need numbers (int or float) on both sides
#ifdef BORG_EXPECT_FAILURE
constexpr auto c = mem::label + 1;
#else
constexpr auto c = mem::count + 1;
#endif

int main() { return c.lhs.is_condition_node ? 0 : 1; }
