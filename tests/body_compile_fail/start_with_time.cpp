// start() handed a time.
#include "link.hpp"

int main() {
    cf_body::quiet_peer peer;
    borg::body::pioneer_connection robot{cf_body::link{peer}};
// expect: borg body: pioneer_connection::start() takes no time: the connection reads its own clock
#ifdef BORG_EXPECT_FAILURE
    robot.start(12.5);
#else
    robot.start();
#endif
    return 0;
}
