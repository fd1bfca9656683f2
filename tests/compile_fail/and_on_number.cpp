// `&&` with a number on one side.
#include "schema.hpp"

using namespace cf;

// expect: borg condition: 'and' / 'or' (&&, ||) need bool on both sides
#ifdef BORG_EXPECT_FAILURE
constexpr auto c = mem::count && mem::holding;
#else
constexpr auto c = (mem::count > 0) && mem::holding;
#endif

int main() { return c.lhs.is_condition_node ? 0 : 1; }
