// exec.selector(behavior{}) of a behavior outside the executive's graph.
#include "implementations.hpp"

int main() {
    borg::executive<gcf::leaf> exec;
// expect: borg executive: the behavior is not part of this executive's graph
#ifdef BORG_EXPECT_FAILURE
    (void)exec.selector(gcf::loop_a{});
#else
    (void)exec.selector(gcf::leaf{});
#endif
    exec.start();
    exec.tick(0);
}
