// A name near a hook, meant: allowed by specialising borg::allow_similar_hook_names (the control).
#include "implementations.hpp"

// expect: borg implementation: a member is named one edit away from the hook on_stop, which the implementation does not have, so borg would never call it; did you mean on_stop?
#ifdef BORG_EXPECT_FAILURE
struct gcf::parent_1 {
    void onStop(auto&) {}  // a callback of the vendor's, not a hook
};
#else
struct gcf::parent_1 {
    void onStop(auto&) {}  // a callback of the vendor's, not a hook
};
template <>
struct borg::allow_similar_hook_names<gcf::parent_1> {
    static constexpr bool value = true;
};
#endif

int main() {
    borg::executive<gcf::parent> exec;
    exec.start();
    exec.tick(0);
    exec.stop();
}
