// on_start in camelCase: never called.
#include "implementations.hpp"

// expect: borg implementation: a member is named one edit away from the hook on_start, which the implementation does not have, so borg would never call it; did you mean on_start?
#ifdef BORG_EXPECT_FAILURE
struct gcf::parent_1 {
    void onStart(auto&) {}
};
#else
struct gcf::parent_1 {
    void on_start(auto&) {}
};
#endif

int main() {
    borg::executive<gcf::parent> exec;
    exec.start();
    exec.tick(0);
    exec.stop();
}
