// executive<X> with the implementation's declaration in place of its behavior.
#include "implementations.hpp"

// expect: borg executive: the Root argument is an implementation declaration, not a behavior
int main() {
#ifdef BORG_EXPECT_FAILURE
    borg::executive<gcf::leaf_1_declaration> exec;
#else
    borg::executive<gcf::leaf> exec;
#endif
    exec.start();
    exec.tick(0);
}
