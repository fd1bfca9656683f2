// A precondition names a sibling the implementation does not have.
#include "implementations.hpp"

struct gcf::parent_1 {
// expect: borg graph: a condition names a child that this implementation does not have
// clang errors: 2 (the child lookup reads the value of the class that fails)
#ifdef BORG_EXPECT_FAILURE
    static constexpr auto second_starts = borg::when(borg::child<"frist">.finished());
#else
    static constexpr auto second_starts = borg::when(borg::child<"first">.finished());
#endif
    static constexpr auto children = borg::children(borg::declare_child<gcf::leaf>("first", {}, borg::always),
                                                    borg::declare_child<gcf::leaf>("second", {}, second_starts));
};

int main() {
    borg::executive<gcf::parent> exec;
    exec.start();
    exec.tick(0);
}
