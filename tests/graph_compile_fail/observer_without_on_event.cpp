// An observer whose on_event is misnamed: it would receive nothing.
#include "implementations.hpp"

struct printer {
    int events = 0;
#ifdef BORG_EXPECT_FAILURE
    void onEvent(const borg::trace_event&) { ++events; }
#else
    void on_event(const borg::trace_event&) { ++events; }
#endif
};

// expect: borg executive: the Observer argument (this error's template argument) has no on_event that the executive can call
int main() {
#ifdef BORG_EXPECT_FAILURE
    borg::executive<gcf::leaf, borg::no_body, printer> exec;
#else
    borg::executive<gcf::leaf, borg::no_body, printer> exec;
#endif
    exec.start();
    exec.tick(0);
}
