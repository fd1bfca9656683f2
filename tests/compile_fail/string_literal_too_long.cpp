// A borg::string built from a literal longer than its capacity.
#include "schema.hpp"

using namespace cf;

// expect: borg::string: the literal is longer than the string's capacity
#ifdef BORG_EXPECT_FAILURE
constexpr params p{.object = "a paper cup"};
#else
constexpr params p{.object = "cup"};
#endif

int main() { return p.object.size() == 0 ? 1 : 0; }
