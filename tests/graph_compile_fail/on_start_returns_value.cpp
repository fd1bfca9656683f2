// `bool on_start(auto&)`: the executive would drop what it returns.
#include "implementations.hpp"

// expect: borg implementation: on_start(ctx) returns a value, which the executive would drop
#ifdef BORG_EXPECT_FAILURE
struct gcf::parent_1 {
    bool on_start(auto&) { return true; }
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
