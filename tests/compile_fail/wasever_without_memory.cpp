// m.wasever around a condition that reads no memory key.
#include "schema.hpp"

using namespace cf;
using namespace borg::conditions;

// expect: borg condition: m.isnow(...) / m.wasever(...) around something that reads no memory key
#ifdef BORG_EXPECT_FAILURE
constexpr auto c = wasever(lit(1) == 1);
#else
constexpr auto c = wasever(mem::count == 1);
#endif

int main() { return c.inner.is_condition_node ? 0 : 1; }
