// A private update: the executive cannot call it.
#include "implementations.hpp"

// expect: borg implementation: update exists but cannot be called as update(ctx) with the implementation's context
#ifdef BORG_EXPECT_FAILURE
struct gcf::parent_1 {
private:
    void update(auto&) {}
};
#else
struct gcf::parent_1 {
    void update(auto&) {}
};
#endif

int main() {
    borg::executive<gcf::parent> exec;
    exec.start();
    exec.tick(0);
    exec.stop();
}
