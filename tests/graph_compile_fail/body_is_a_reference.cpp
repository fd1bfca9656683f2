// A reference as the Body argument.
#include "implementations.hpp"

struct wheels {
    double speed = 0;
};

// expect: borg executive: the Body argument (this error's template argument) is not an object type
int main() {
#ifdef BORG_EXPECT_FAILURE
    wheels body;
    borg::executive<gcf::leaf, wheels&> exec{body};
#else
    wheels body;
    borg::executive<gcf::leaf, wheels> exec{body};
#endif
    exec.start();
    exec.tick(0);
}
