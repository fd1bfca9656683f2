// m.value(key) with a key of another schema: the same error as m.value<Key>().
#include "implementations.hpp"

namespace other::keys {
struct flag {  // declared like gcf::keys::flag, but not in gcf's schema
    static constexpr std::string_view name = "flag";
    using type = bool;
    static constexpr double freshness = 5.0;
    static constexpr std::size_t index = 0;
};
}  // namespace other::keys

struct gcf::needs_child_with {
    static constexpr auto children = borg::children(borg::declare_child<gcf::leaf>("helper", {}, borg::always));
};
struct gcf::needs_child_without {
    static constexpr auto children = borg::children(borg::declare_child<gcf::leaf>("helper", {}, borg::always));
};

int main() {
    borg::executive<gcf::needs_child> exec;
// expect: borg memory: the key is not part of this memory's schema
#ifdef BORG_EXPECT_FAILURE
    (void)exec.memory().value(other::keys::flag{});
#else
    (void)exec.memory().value(gcf::mem::flag);
#endif
    exec.start();
    exec.tick(0);
}
