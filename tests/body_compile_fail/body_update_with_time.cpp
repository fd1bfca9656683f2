// body_controller::update(now, memory): the body's time is its connections'.
#include "borg/memory.hpp"
#include "link.hpp"

int main() {
    cf_body::quiet_peer peer;
    borg::body::pioneer_connection robot{cf_body::link{peer}};
    borg::body::body_controller body{robot};
    int memory = 0;
// expect: borg body: body_controller::update(memory) takes no time: the connections read their own clock
#ifdef BORG_EXPECT_FAILURE
    body.update(3.0, memory);
#else
    (void)memory;
    body.update();
#endif
    return 0;
}
