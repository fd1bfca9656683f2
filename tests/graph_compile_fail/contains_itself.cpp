// loop_a's implementation starts loop_b, whose implementation starts loop_a again.
#include "implementations.hpp"

struct gcf::loop_a_1 {
    static constexpr auto children = borg::children(borg::declare_child<gcf::loop_b>("b", {}, borg::always));
};
struct gcf::loop_b_1 {
// expect: borg graph: a behavior contains itself
// clang errors: 11 (the containment check reads the value of the class that fails)
#ifdef BORG_EXPECT_FAILURE
    static constexpr auto children = borg::children(borg::declare_child<gcf::loop_a>("a", {}, borg::always));
#else
    static constexpr auto children = borg::children(borg::declare_child<gcf::leaf>("leaf", {}, borg::always));
#endif
};

int main() {
    borg::executive<gcf::loop_a> exec;
    exec.start();
    exec.tick(0);
}
