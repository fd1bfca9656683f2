// A plain C++ integer as an array key's index: its range cannot be checked.
#include "array_schema.hpp"

using namespace cfa;

// expect: borg condition: index an array key by a constant borg::index<I>
#ifdef BORG_EXPECT_FAILURE
constexpr auto c = mem::sonar[2] < 0.4;
#else
constexpr auto c = mem::sonar[borg::index<2>] < 0.4;
#endif

int main() { return c.is_condition_node ? 0 : 1; }
