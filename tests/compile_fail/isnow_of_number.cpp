// m.isnow around a number, not a bool condition.
#include "schema.hpp"

using namespace cf;
using namespace borg::conditions;

// expect: borg condition: m.isnow(...) and m.wasever(...) need a bool condition inside
#ifdef BORG_EXPECT_FAILURE
constexpr auto c = isnow(mem::count + 1);
#else
constexpr auto c = isnow(mem::count + 1 > 2);
#endif

int main() { return c.inner.is_condition_node ? 0 : 1; }
