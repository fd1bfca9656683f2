// executive<X> with the memory schema.
#include "implementations.hpp"

// expect: borg executive: the Root argument is a memory schema, not a behavior
int main() {
#ifdef BORG_EXPECT_FAILURE
    borg::executive<gcf::memory_schema> exec;
#else
    borg::executive<gcf::leaf> exec;
#endif
    exec.start();
    exec.tick(0);
}
