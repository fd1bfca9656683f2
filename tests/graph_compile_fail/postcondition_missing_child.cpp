// needs_child's postcondition names child 'helper'; one implementation lacks it.
#include "implementations.hpp"

struct gcf::needs_child_with {
    static constexpr auto children = borg::children(borg::declare_child<gcf::leaf>("helper", {}, borg::always));
};
struct gcf::needs_child_without {
// expect: borg graph: a condition names a child that this implementation does not have
// clang errors: 2 (the child lookup reads the value of the class that fails)
#ifdef BORG_EXPECT_FAILURE
    static constexpr auto children = borg::children(borg::declare_child<gcf::leaf>("helpr", {}, borg::always));
#else
    static constexpr auto children = borg::children(borg::declare_child<gcf::leaf>("helper", {}, borg::always));
#endif
};

int main() {
    borg::executive<gcf::needs_child> exec;
    exec.start();
    exec.tick(0);
}
