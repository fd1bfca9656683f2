// The concepts of include/borg/concepts/: what each takes and what it does not.
#include <doctest/doctest.h>

#include "behaviors.hpp"

#include <borg/concepts/behavior_declaration.hpp>
#include <borg/concepts/body_type.hpp>
#include <borg/concepts/implementation.hpp>
#include <borg/concepts/implementation_declaration.hpp>
#include <borg/concepts/implementation_for.hpp>
#include <borg/concepts/observer.hpp>
#include <borg/context.hpp>
#include <borg/executive.hpp>
#include <borg/memory_schema.hpp>
#include <borg/trace.hpp>

struct ut::leaf_1 {};
struct ut::loop_a_1 {};
struct ut::loop_b_1 {};
struct ut::needs_child_with {
    static constexpr auto children = borg::children(borg::declare_child<ut::leaf>("helper", {}, borg::always));
};
struct ut::needs_child_without {
    static constexpr auto children = borg::children(borg::declare_child<ut::leaf>("helper", {}, borg::always));
};
struct ut::parent_1 {
    void update(auto&) {}
};

namespace {

// ---------------------------------------------------------------- declarations
static_assert(borg::behavior_declaration<ut::leaf> && borg::behavior_declaration<ut::needs_child>);
static_assert(!borg::behavior_declaration<ut::leaf_1_declaration>);
static_assert(!borg::behavior_declaration<ut::leaf_1> && !borg::behavior_declaration<ut::leaf_params>);
static_assert(!borg::behavior_declaration<ut::memory_schema> && !borg::behavior_declaration<ut::keys::flag>);
static_assert(!borg::behavior_declaration<decltype(ut::ab.leaf())> && !borg::behavior_declaration<int>);
static_assert(!borg::behavior_declaration<ut::leaf&>);
struct no_implementations : ut::leaf {
    using implementations = borg::type_list<>;
};
static_assert(!borg::behavior_declaration<no_implementations>);
static_assert(borg::implementation_declaration<ut::leaf_1_declaration>);
static_assert(!borg::implementation_declaration<ut::leaf> && !borg::implementation_declaration<ut::leaf_1>);
static_assert(borg::memory_schema<ut::memory_schema> && !borg::memory_schema<ut::leaf>);

// ---------------------------------------------------------------- bodies and observers
struct wheels {
    double speed = 0;
};
struct printer {
    void on_event(const borg::trace_event&) {}
};
struct misnamed_printer {
    void onEvent(const borg::trace_event&) {}
};
struct counting_printer {
    int on_event(const borg::trace_event&) { return 1; }
};
static_assert(borg::body_type<wheels> && borg::body_type<borg::no_body> && borg::body_type<const wheels>);
static_assert(!borg::body_type<wheels&> && !borg::body_type<void> && !borg::body_type<wheels[2]>);
static_assert(!borg::body_type<printer> && !borg::body_type<ut::leaf>);
static_assert(borg::observer<borg::no_observer> && borg::observer<printer> && borg::observer<borg::trace_recorder<4>>);
static_assert(!borg::observer<misnamed_printer> && !borg::observer<counting_printer> && !borg::observer<printer&>);
static_assert(!borg::observer<wheels>);

// ---------------------------------------------------------------- implementations
struct empty_implementation {};
struct with_hooks {
    void on_start(auto&) {}
    void update(auto&) {}
    void on_stop(auto&) {}
};
struct with_typo {
    void udpate(auto&) {}
};
struct with_typo_allowed {
    static constexpr bool borg_allow_similar_names = true;
    void udpate(auto&) {}
};
struct with_counter_beside_update {  // `updates` is near update, but update is there
    int updates = 0;
    void update(auto&) { ++updates; }
};
struct needs_argument {
    explicit needs_argument(int) {}
};
struct closed final {
    void update(auto&) {}
};
static_assert(borg::implementation<empty_implementation> && borg::implementation<with_hooks>);
static_assert(borg::implementation<with_typo_allowed> && borg::implementation<with_counter_beside_update>);
static_assert(borg::implementation<closed>);
struct plural {  // a trailing 's' is not among the likely misspellings (see borg/detail/similar_hook_names.hpp)
    int updates = 0;
};
static_assert(borg::implementation<plural>);
static_assert(!borg::implementation<with_typo> && !borg::implementation<needs_argument> && !borg::implementation<int>);
static_assert(!borg::implementation<ut::loop_a_1_declaration*>);

// With the context the executive gives them.
using exec_type = borg::executive<ut::parent>;
using context = borg::implementation_context<ut::parent, ut::parent_1_declaration, exec_type>;
struct update_without_context {
    void update() {}
};
struct update_returning {
    bool update(auto&) { return true; }
};
struct on_stop_of_int {
    void on_stop(int) {}
};
static_assert(borg::implementation_for<with_hooks, context> && borg::implementation_for<empty_implementation, context>);
static_assert(borg::implementation_for<closed, context>);
static_assert(!borg::implementation_for<update_without_context, context>);
static_assert(!borg::implementation_for<update_returning, context>);
static_assert(!borg::implementation_for<on_stop_of_int, context> && !borg::implementation_for<with_typo, context>);

}  // namespace

TEST_CASE("concepts: a graph whose types all satisfy them runs") {
    static_assert(borg::implementation_for<ut::parent_1, context>);
    exec_type exec;
    exec.start();
    exec.tick(0.0);
    CHECK(exec.status() == borg::status::running);
}
