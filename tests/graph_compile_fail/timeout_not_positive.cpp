// A behavior declared by hand (not by borg-gen, which refuses it) whose
// timeout is not a positive number of seconds.
#include "implementations.hpp"

struct hand_leaf {
    static constexpr std::string_view name = "hand_leaf";
    static constexpr std::string_view description = "";
    using params_type = gcf::leaf_params;
    using memory_schema = gcf::memory_schema;
    static constexpr auto postcondition = gcf::leaf::postcondition;
    static constexpr auto exceptions = borg::declarations();
// expect: borg: a behavior's timeout must be a positive number of seconds, or borg::no_timeout
// clang errors: 3 (the executive, completing the instance types first, reads the size of the class that fails)
#ifdef BORG_EXPECT_FAILURE
    static constexpr double timeout = 0.0;
#else
    static constexpr double timeout = 2.5;
#endif
    static constexpr borg::selector_kind selector = borg::selector_kind::fixed;
    static constexpr borg::reward_kind reward = borg::reward_kind::success;
    static constexpr unsigned retry_next = 0;
    using implementations = borg::type_list<gcf::leaf_1_declaration>;
};

int main() {
    borg::executive<hand_leaf> exec;
    exec.start();
    exec.tick(0);
}
