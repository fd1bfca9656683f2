// m.write(mem::k, v, t) with a value of the wrong type: the same error as m.write<Key>(v, t).
#include "implementations.hpp"

struct gcf::needs_child_with {
    static constexpr auto children = borg::children(borg::declare_child<gcf::leaf>("helper", {}, borg::always));
};
struct gcf::needs_child_without {
    static constexpr auto children = borg::children(borg::declare_child<gcf::leaf>("helper", {}, borg::always));
};

int main() {
    borg::executive<gcf::needs_child> exec;
// expect: borg memory: the value written has the wrong type for this key
#ifdef BORG_EXPECT_FAILURE
    exec.memory().write(gcf::mem::flag, 1.5, 0.0);  // flag is a bool
#else
    exec.memory().write(gcf::mem::flag, true, 0.0);
#endif
    exec.start();
    exec.tick(0);
}
