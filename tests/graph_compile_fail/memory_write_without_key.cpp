// m.write(v, t) without a key (a slip of m.write(mem::k, v, t)): one message.
#include "implementations.hpp"

struct gcf::needs_child_with {
    static constexpr auto children = borg::children(borg::declare_child<gcf::leaf>("helper", {}, borg::always));
};
struct gcf::needs_child_without {
    static constexpr auto children = borg::children(borg::declare_child<gcf::leaf>("helper", {}, borg::always));
};

int main() {
    borg::executive<gcf::needs_child> exec;
// expect: borg memory: the first argument names no memory key; pass the key's constant (mem::<key>) or an object of its declaration (keys::<key>{})
#ifdef BORG_EXPECT_FAILURE
    exec.memory().write(true, 0.0);
#else
    exec.memory().write(gcf::mem::flag, true, 0.0);
#endif
    exec.start();
    exec.tick(0);
}
