// The demo's old pattern: connect() on the connection's clock, then update()
// with seconds since the program started (another time base).
#include <chrono>

#include "link.hpp"

int main() {
    cf_body::quiet_peer peer;
    borg::body::pioneer_connection robot{cf_body::link{peer}};
    (void)robot.connect();
    const auto origin = std::chrono::steady_clock::now();
    const double since_start = std::chrono::duration<double>(std::chrono::steady_clock::now() - origin).count();
// expect: borg body: pioneer_connection::update() takes no time: the connection reads its own clock
#ifdef BORG_EXPECT_FAILURE
    robot.update(since_start);
#else
    (void)since_start;
    robot.update();
#endif
    return 0;
}
