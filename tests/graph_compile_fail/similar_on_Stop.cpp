// on_stop with a capital, beside a correct update: on_stop is never called.
#include "implementations.hpp"

// expect: borg implementation: a member is named one edit away from the hook on_stop, which the implementation does not have, so borg would never call it; did you mean on_stop?
#ifdef BORG_EXPECT_FAILURE
struct gcf::parent_1 {
    void update(auto&) {}
    void on_Stop(auto&) {}
};
#else
struct gcf::parent_1 {
    void update(auto&) {}
    void on_stop(auto&) {}
};
#endif

int main() {
    borg::executive<gcf::parent> exec;
    exec.start();
    exec.tick(0);
    exec.stop();
}
