// executive<X> with what ab.leaf() gives.
#include "implementations.hpp"

// expect: borg executive: the Root argument is a borg::behavior_spec (what ab.<behavior>(params) gives a child), not a behavior
int main() {
#ifdef BORG_EXPECT_FAILURE
    borg::executive<decltype(gcf::ab.leaf())> exec;
#else
    borg::executive<gcf::leaf> exec;
#endif
    exec.start();
    exec.tick(0);
}
