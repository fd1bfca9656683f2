// Looking up a memory key the schema does not declare.
#include <type_traits>

#include "schema.hpp"

using namespace cf;

// expect: borg memory: no memory key of that name is declared
#ifdef BORG_EXPECT_FAILURE
using k = borg::key_named_t<schema, "cup.weight">;
#else
using k = borg::key_named_t<schema, "cup.count">;
static_assert(std::is_same_v<k, keys::count>);
#endif

int main() { return 0; }
