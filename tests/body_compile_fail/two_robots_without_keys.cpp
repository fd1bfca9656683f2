// A body of two Pioneers without key prefixes cannot write their state into
// one memory: both would write the same keys.
#include "two_robots_schema.hpp"

int main() {
    cf_two::two_links links;
    cf_two::memory memory;
#ifdef BORG_EXPECT_FAILURE
    borg::body::body_controller body{links.a, links.b};
#else
    borg::body::body_controller body{borg::body::robot_keys<"left.", "right.">{}, links.a, links.b};
#endif
    static_assert(decltype(body)::size == 2);
// expect: borg body: the Pioneers of a body of several write their state under a key prefix each
    body.update(memory);
    return 0;
}
