// A borg::string built from a literal longer than its capacity.
#include "schema.hpp"

using namespace cf;

#ifdef BORG_EXPECT_FAILURE
constexpr params p{.object = "a paper cup"};
#else
constexpr params p{.object = "cup"};
#endif

int main() { return p.object.size() == 0 ? 1 : 0; }
