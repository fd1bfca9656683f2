// A body of two Pioneers whose second prefix is misspelt: the memory declares
// no key of pioneer(1), which the error names with its unit and prefix
// (pioneer_keys_declared<1, schema, 'r', 'i', 'g', 't', 'h', '.'> in the instantiation).
#include "two_robots_schema.hpp"

int main() {
    cf_two::two_links links;
    cf_two::memory memory;
#ifdef BORG_EXPECT_FAILURE
    borg::body::body_controller body{borg::body::robot_keys<"left.", "rigth.">{}, links.a, links.b};
#else
    borg::body::body_controller body{borg::body::robot_keys<"left.", "right.">{}, links.a, links.b};
#endif
// expect: borg body: the memory declares no key of pioneer(Unit) with its prefix
    body.update(memory);
    return 0;
}
