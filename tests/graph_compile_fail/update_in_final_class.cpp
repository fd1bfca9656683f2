// A final class (which cannot be probed for names) with update(int): found because &T::update names it.
#include "implementations.hpp"

// expect: borg implementation: update exists but cannot be called as update(ctx) with the implementation's context
#ifdef BORG_EXPECT_FAILURE
struct gcf::parent_1 final {
    void update(int) {}
};
#else
struct gcf::parent_1 final {
    void update(auto&) {}
};
#endif

int main() {
    borg::executive<gcf::parent> exec;
    exec.start();
    exec.tick(0);
    exec.stop();
}
