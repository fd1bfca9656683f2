// A data member named update: not a function.
#include "implementations.hpp"

// expect: borg implementation: update exists but cannot be called as update(ctx) with the implementation's context
#ifdef BORG_EXPECT_FAILURE
struct gcf::parent_1 {
    int update = 0;
};
#else
struct gcf::parent_1 {
    int updates = 0;
    void update(auto&) { ++updates; }
};
#endif

int main() {
    borg::executive<gcf::parent> exec;
    exec.start();
    exec.tick(0);
    exec.stop();
}
