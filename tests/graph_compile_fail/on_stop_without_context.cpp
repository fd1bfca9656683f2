// `void on_stop()`: it takes no context.
#include "implementations.hpp"

// expect: borg implementation: on_stop exists but cannot be called as on_stop(ctx) with the implementation's context
#ifdef BORG_EXPECT_FAILURE
struct gcf::parent_1 {
    void on_stop() {}
};
#else
struct gcf::parent_1 {
    void on_stop(auto&) {}
};
#endif

int main() {
    borg::executive<gcf::parent> exec;
    exec.start();
    exec.tick(0);
    exec.stop();
}
