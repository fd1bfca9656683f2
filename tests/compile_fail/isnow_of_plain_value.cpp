// m.isnow around a plain C++ value, not a condition.
#include "schema.hpp"

using namespace cf;
using namespace borg::conditions;

// expect: borg condition: m.isnow(...) / m.wasever(...) around a plain C++ value, which reads no memory key
// errors: 2 (the condition that uses the refused query follows)
#ifdef BORG_EXPECT_FAILURE
constexpr bool always = true;
constexpr auto c = isnow(always);
int main() { return 0; }
#else
constexpr auto c = isnow(mem::holding);
int main() { return c.inner.is_condition_node ? 0 : 1; }
#endif
