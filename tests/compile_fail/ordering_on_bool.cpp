// `<` on bools.
#include "schema.hpp"

using namespace cf;

// expect: borg condition: '<', '<=', '>' and '>=' compare numbers only (int or float)
#ifdef BORG_EXPECT_FAILURE
constexpr auto c = mem::holding < true;
#else
constexpr auto c = mem::count < 3;
#endif

int main() { return c.lhs.is_condition_node ? 0 : 1; }
