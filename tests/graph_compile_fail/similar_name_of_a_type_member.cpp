// A member type named like a hook misspelt counts too (any kind of member).
#include "implementations.hpp"

// expect: borg implementation: a member is named one edit away from the hook on_stop, which the implementation does not have, so borg would never call it; did you mean on_stop?
#ifdef BORG_EXPECT_FAILURE
struct gcf::parent_1 {
    using onstop = int;
};
#else
struct gcf::parent_1 {
    using stop_kind = int;
};
#endif

int main() {
    borg::executive<gcf::parent> exec;
    exec.start();
    exec.tick(0);
    exec.stop();
}
