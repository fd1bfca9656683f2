// The observer given as the Body argument (the second): it would receive nothing.
#include "implementations.hpp"
#include <borg/trace.hpp>

// expect: borg executive: the Body argument is an observer (it has on_event); the observer is the executive's third argument
int main() {
#ifdef BORG_EXPECT_FAILURE
    borg::executive<gcf::leaf, borg::trace_recorder<8>> exec;
#else
    borg::executive<gcf::leaf, borg::no_body, borg::trace_recorder<8>> exec;
#endif
    exec.start();
    exec.tick(0);
}
