// executive<X> with a class that has the members of a behavior, but implementations not a type_list.
#include "implementations.hpp"

struct almost_a_behavior : gcf::leaf {
    using implementations = void;
};

// expect: borg executive: the Root argument is not a behavior declaration: it has the members of one, but not of their kinds
int main() {
#ifdef BORG_EXPECT_FAILURE
    borg::executive<almost_a_behavior> exec;
#else
    borg::executive<gcf::leaf> exec;
#endif
    exec.start();
    exec.tick(0);
}
