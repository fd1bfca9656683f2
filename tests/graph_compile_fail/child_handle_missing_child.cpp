// ctx.child(c) names a child the implementation does not have: the same
// error as ctx.template child<"name">(), naming behavior, implementation and child.
// clang errors: 2 (the child lookup reads the value of the class that fails)
#include "implementations.hpp"

struct gcf::parent_1 {
    static constexpr auto children = borg::children(borg::declare_child<gcf::leaf>("first", {}, borg::always),
                                                    borg::declare_child<gcf::leaf>("second", {}, borg::always));
    void update(auto& ctx) {
// expect: borg graph: a condition names a child that this implementation does not have
#ifdef BORG_EXPECT_FAILURE
        (void)ctx.child(borg::child<"frist">).failed();
#else
        (void)ctx.child(borg::child<"first">).failed();
#endif
    }
};

int main() {
    borg::executive<gcf::parent> exec;
    exec.start();
    exec.tick(0);
}
