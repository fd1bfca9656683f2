// `!` on a number.
#include "schema.hpp"

using namespace cf;

// expect: borg condition: 'not' (!) needs a bool
#ifdef BORG_EXPECT_FAILURE
constexpr auto c = !mem::count;
#else
constexpr auto c = !(mem::count == 0);
#endif

int main() { return c.operand.is_condition_node ? 0 : 1; }
