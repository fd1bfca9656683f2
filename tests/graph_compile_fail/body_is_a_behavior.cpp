// A behavior as the Body argument.
#include "implementations.hpp"

// expect: borg executive: the Body argument is a behavior declaration
int main() {
#ifdef BORG_EXPECT_FAILURE
    borg::executive<gcf::leaf, gcf::parent> exec;
#else
    borg::executive<gcf::leaf> exec;
#endif
    exec.start();
    exec.tick(0);
}
