// An array key read as one value.
#include "array_schema.hpp"

using namespace cfa;

int main() {
    const borg::memory<schema> m;
// expect: borg memory: this is an array key; name an element: value(key, index)
#ifdef BORG_EXPECT_FAILURE
    return m.value(mem::sonar).has_value() ? 1 : 0;
#else
    return m.value(mem::sonar, 1).has_value() ? 1 : 0;
#endif
}
