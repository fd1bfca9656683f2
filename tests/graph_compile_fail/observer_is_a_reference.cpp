// A reference as the Observer argument: the executive keeps its observer by value.
#include "implementations.hpp"
#include <borg/trace.hpp>

// expect: borg executive: the Observer argument (this error's template argument) is not an object type
int main() {
#ifdef BORG_EXPECT_FAILURE
    borg::executive<gcf::leaf, borg::no_body, borg::trace_recorder<8>&> exec;
#else
    borg::executive<gcf::leaf, borg::no_body, borg::trace_recorder<8>> exec;
#endif
    exec.start();
    exec.tick(0);
}
