// A body given fewer key prefixes than connections.
#include "two_robots_schema.hpp"

int main() {
    cf_two::two_links links;
    cf_two::memory memory;
#ifdef BORG_EXPECT_FAILURE
// expect: borg body: robot_keys<...> takes one key prefix per connection of the body
    borg::body::body_controller<cf_body::link, 2, borg::body::steady_clock_seconds, borg::body::robot_keys<"left.">> body{
        links.a, links.b};
#else
    borg::body::body_controller<cf_body::link, 2, borg::body::steady_clock_seconds,
                                borg::body::robot_keys<"left.", "right.">>
        body{links.a, links.b};
#endif
    body.update(memory);
    return 0;
}
