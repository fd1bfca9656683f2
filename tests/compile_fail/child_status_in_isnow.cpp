// A child's status inside m.isnow.
#include "schema.hpp"

using namespace cf;
using namespace borg::conditions;

// expect: borg condition: m.isnow(...) / m.wasever(...) cannot contain a child's status
// errors: 2 (the condition that uses the refused query follows)
#ifdef BORG_EXPECT_FAILURE
constexpr auto c = isnow(mem::holding && child<"grab">.finished());
#else
constexpr auto c = isnow(mem::holding) && child<"grab">.finished();
#endif

int main() { return c.lhs.is_condition_node ? 0 : 1; }
