// A name near a hook, meant: allowed by borg_allow_similar_names (the control).
#include "implementations.hpp"

// expect: borg implementation: a member is named one edit away from the hook on_start, which the implementation does not have, so borg would never call it; did you mean on_start?
#ifdef BORG_EXPECT_FAILURE
struct gcf::parent_1 {
    void on_stat(auto&) {}  // a helper, not a hook
    void update(auto& ctx) { on_stat(ctx); }
};
#else
struct gcf::parent_1 {
    static constexpr bool borg_allow_similar_names = true;
    void on_stat(auto&) {}  // a helper, not a hook
    void update(auto& ctx) { on_stat(ctx); }
};
#endif

int main() {
    borg::executive<gcf::parent> exec;
    exec.start();
    exec.tick(0);
    exec.stop();
}
