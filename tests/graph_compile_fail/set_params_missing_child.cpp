// ctx.set_params(c, params) names a child the implementation does not have.
// clang errors: 2 (the child lookup reads the value of the class that fails)
#include "implementations.hpp"

struct gcf::parent_1 {
    static constexpr auto children = borg::children(borg::declare_child<gcf::leaf>("first", {}, borg::always),
                                                    borg::declare_child<gcf::leaf>("second", {}, borg::always));
    void update(auto& ctx) {
// expect: borg graph: a condition names a child that this implementation does not have
#ifdef BORG_EXPECT_FAILURE
        ctx.set_params(borg::child<"secnod">, {});
#else
        ctx.set_params(borg::child<"second">, {});
#endif
    }
};

int main() {
    borg::executive<gcf::parent> exec;
    exec.start();
    exec.tick(0);
}
