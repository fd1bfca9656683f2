// Two Pioneers of one body with one key prefix.
#include "two_robots_schema.hpp"

int main() {
    cf_two::two_links links;
    cf_two::memory memory;
#ifdef BORG_EXPECT_FAILURE
// expect: borg body: two Pioneers of one body have the same key prefix
    borg::body::body_controller body{borg::body::robot_keys<"left.", "left.">{}, links.a, links.b};
#else
    borg::body::body_controller body{borg::body::robot_keys<"left.", "right.">{}, links.a, links.b};
#endif
    body.update(memory);
    return 0;
}
