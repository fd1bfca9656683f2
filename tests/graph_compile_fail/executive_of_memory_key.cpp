// executive<X> with a memory key's declaration.
#include "implementations.hpp"

// expect: borg executive: the Root argument is a memory key declaration, not a behavior
int main() {
#ifdef BORG_EXPECT_FAILURE
    borg::executive<gcf::keys::flag> exec;
#else
    borg::executive<gcf::leaf> exec;
#endif
    exec.start();
    exec.tick(0);
}
