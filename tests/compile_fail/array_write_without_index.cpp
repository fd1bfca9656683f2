// One value written to an array key, without an index.
#include "array_schema.hpp"

using namespace cfa;

int main() {
    borg::memory<schema> m;
// expect: borg memory: this is an array key; write one element, write(key, index, value, t)
#ifdef BORG_EXPECT_FAILURE
    const auto st = m.write(mem::sonar, 0.5, 1.0);
#else
    const auto st = m.write(mem::sonar, 1, 0.5, 1.0);
#endif
    return st == borg::write_status::ok ? 0 : 1;
}
