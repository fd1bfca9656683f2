// An implementation listed in behaviors.config with no C++ type.
#include "implementations.hpp"

// expect: borg graph: an implementation listed in behaviors.config has no C++ type
// errors: 2 (the implementation state then holds an incomplete type)
// clang errors: 6 (every use of the implementation reads the value of the class that fails)
#ifndef BORG_EXPECT_FAILURE
struct gcf::needs_child_with {
    static constexpr auto children = borg::children(borg::declare_child<gcf::leaf>("helper", {}, borg::always));
};
#endif
struct gcf::needs_child_without {
    static constexpr auto children = borg::children(borg::declare_child<gcf::leaf>("helper", {}, borg::always));
};

int main() {
    borg::executive<gcf::needs_child> exec;
    exec.start();
    exec.tick(0);
}
