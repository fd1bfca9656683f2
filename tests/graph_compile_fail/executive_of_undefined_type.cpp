// executive<X> with a type declared but not defined (the generated header declares the implementations' types).
#include "implementations.hpp"

// expect: borg executive: the Root argument (this error's template argument) is declared but not defined
int main() {
#ifdef BORG_EXPECT_FAILURE
    borg::executive<gcf::loop_a_1> exec;
#else
    borg::executive<gcf::leaf> exec;
#endif
    exec.start();
    exec.tick(0);
}
