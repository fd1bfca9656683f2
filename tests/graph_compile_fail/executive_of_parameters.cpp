// executive<X> with a behavior's parameter struct: it lacks name, the first member of a behavior.
#include "implementations.hpp"

// expect: borg executive: the Root argument is not a behavior declaration: it lacks the member this error's template arguments name
int main() {
#ifdef BORG_EXPECT_FAILURE
    borg::executive<gcf::leaf_params> exec;
#else
    borg::executive<gcf::leaf> exec;
#endif
    exec.start();
    exec.tick(0);
}
