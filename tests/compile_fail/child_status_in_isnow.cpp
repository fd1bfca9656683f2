// A child's status inside m.isnow.
#include "schema.hpp"

using namespace cf;
using namespace borg::conditions;

#ifdef BORG_EXPECT_FAILURE
constexpr auto c = isnow(mem::holding && child<"grab">.finished());
#else
constexpr auto c = isnow(mem::holding) && child<"grab">.finished();
#endif

int main() { return c.lhs.is_condition_node ? 0 : 1; }
