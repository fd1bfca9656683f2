// An observer whose on_event returns a value, which the executive would drop.
#include "implementations.hpp"

struct counter {
    int events = 0;
#ifdef BORG_EXPECT_FAILURE
    bool on_event(const borg::trace_event&) { return ++events > 0; }
#else
    void on_event(const borg::trace_event&) { ++events; }
#endif
};

// expect: borg executive: the Observer's on_event returns a value, which the executive would drop
int main() {
#ifdef BORG_EXPECT_FAILURE
    borg::executive<gcf::leaf, borg::no_body, counter> exec;
#else
    borg::executive<gcf::leaf, borg::no_body, counter> exec;
#endif
    exec.start();
    exec.tick(0);
}
