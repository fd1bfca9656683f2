// update with a capital: never called.
#include "implementations.hpp"

// expect: borg implementation: a member is named one edit away from the hook update, which the implementation does not have, so borg would never call it; did you mean update?
#ifdef BORG_EXPECT_FAILURE
struct gcf::parent_1 {
    template <class Ctx>
    void Update(Ctx&) {}
};
#else
struct gcf::parent_1 {
    template <class Ctx>
    void update(Ctx&) {}
};
#endif

int main() {
    borg::executive<gcf::parent> exec;
    exec.start();
    exec.tick(0);
    exec.stop();
}
