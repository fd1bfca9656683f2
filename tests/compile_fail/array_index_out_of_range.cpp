// A constant index outside an array key (extent 4): the static_assert's
// instantiation, array_index_in_range<cfa::keys::sonar, 4>, names the key.
#include "array_schema.hpp"

using namespace cfa;

// expect: borg condition: the constant index is outside the array key
#ifdef BORG_EXPECT_FAILURE
constexpr auto c = borg::isnow(mem::sonar[borg::index<4>] < 0.4);
#else
constexpr auto c = borg::isnow(mem::sonar[borg::index<3>] < 0.4);
#endif

int main() { return c.inner.lhs.is_condition_node ? 0 : 1; }
