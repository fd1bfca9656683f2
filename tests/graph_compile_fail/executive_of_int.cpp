// executive<int>.
#include "implementations.hpp"

// expect: borg executive: the Root argument (this error's template argument) is not a class
int main() {
#ifdef BORG_EXPECT_FAILURE
    borg::executive<int> exec;
#else
    borg::executive<gcf::leaf> exec;
#endif
    exec.start();
    exec.tick(0);
}
