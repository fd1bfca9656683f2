// connect() handed a clock of its own, beside the connection's.
#include "link.hpp"

int main() {
    cf_body::quiet_peer peer;
    double t = 0;
    borg::body::pioneer_connection robot{cf_body::link{peer}, borg::body::manual_clock{&t}};
// expect: borg body: pioneer_connection::connect() takes no clock: the connection reads its own
#ifdef BORG_EXPECT_FAILURE
    return robot.connect([&] { return t; }, [&] { t += 0.01; }) ? 0 : 1;
#else
    return robot.connect([&] { t += 0.01; }) ? 0 : 1;
#endif
}
