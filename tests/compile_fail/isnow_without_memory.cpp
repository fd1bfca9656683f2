// m.isnow around a condition that reads no memory key (a parameter and a
// literal only).
#include "schema.hpp"

using namespace cf;
using namespace borg::conditions;

constexpr auto urgent = borg::param<"urgent", &params::urgent>;

// expect: borg condition: m.isnow(...) / m.wasever(...) around something that reads no memory key
#ifdef BORG_EXPECT_FAILURE
constexpr auto c = isnow(urgent || lit(false));
#else
constexpr auto c = isnow(urgent || mem::holding);
#endif

int main() { return c.inner.is_condition_node ? 0 : 1; }
