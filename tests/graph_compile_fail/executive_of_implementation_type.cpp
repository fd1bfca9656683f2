// executive<X> with an implementation's C++ type (it has update).
#include "implementations.hpp"

struct gcf::parent_1 {
    void update(auto&) {}
};

// expect: borg executive: the Root argument is an implementation's C++ type (it has update, on_start or on_stop), not a behavior
int main() {
#ifdef BORG_EXPECT_FAILURE
    borg::executive<gcf::parent_1> exec;
#else
    borg::executive<gcf::parent> exec;
#endif
    exec.start();
    exec.tick(0);
}
