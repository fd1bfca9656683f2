// `int update(auto&) const`: the executive would drop what it returns.
#include "implementations.hpp"

// expect: borg implementation: update(ctx) returns a value, which the executive would drop
#ifdef BORG_EXPECT_FAILURE
struct gcf::parent_1 {
    int update(auto&) const { return 1; }
};
#else
struct gcf::parent_1 {
    void update(auto&) const {}
};
#endif

int main() {
    borg::executive<gcf::parent> exec;
    exec.start();
    exec.tick(0);
    exec.stop();
}
