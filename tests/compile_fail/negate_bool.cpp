// Unary `-` on a bool.
#include "schema.hpp"

using namespace cf;

// expect: borg condition: unary '-' needs a number
#ifdef BORG_EXPECT_FAILURE
constexpr auto c = -mem::holding;
#else
constexpr auto c = -mem::count;
#endif

int main() { return c.operand.is_condition_node ? 0 : 1; }
