// A named_condition (what a precondition, postcondition or exception is)
// over a number.
#include "schema.hpp"

using namespace cf;

// expect: borg condition: a precondition, postcondition or exception must be a bool condition
// clang errors: 2 (the condition then used is incomplete)
#ifdef BORG_EXPECT_FAILURE
constexpr borg::named_condition c{"cup.count", mem::count};
#else
constexpr borg::named_condition c{"cup.count > 0", mem::count > 0};
#endif

int main() { return c.text.empty() ? 1 : 0; }
