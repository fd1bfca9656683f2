// A memory query inside another.
#include "schema.hpp"

using namespace cf;
using namespace borg::conditions;

// expect: borg condition: m.isnow(...) / m.wasever(...) cannot contain another memory query
// errors: 2 (the condition that uses the refused query follows)
#ifdef BORG_EXPECT_FAILURE
constexpr auto c = isnow(isnow(mem::holding == true) && mem::count > 1);
#else
constexpr auto c = isnow(mem::holding == true) && isnow(mem::count > 1);
#endif

int main() { return c.lhs.is_condition_node ? 0 : 1; }
