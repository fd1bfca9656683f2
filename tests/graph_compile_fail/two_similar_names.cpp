// Two members named like hooks misspelt: one error for each, naming it.
#include "implementations.hpp"

// expect: borg implementation: a member is named one edit away from the hook update, which the implementation does not have, so borg would never call it; did you mean update?
// expect: borg implementation: a member is named one edit away from the hook on_stop, which the implementation does not have, so borg would never call it; did you mean on_stop?
#ifdef BORG_EXPECT_FAILURE
struct gcf::parent_1 {
    void updte(auto&) {}
    void on_stpo(auto&) {}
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
