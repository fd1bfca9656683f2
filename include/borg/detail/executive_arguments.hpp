// borg/detail/executive_arguments.hpp - the build error of a
// borg::executive<Root, Body, Observer> whose arguments are not what it
// takes, one per mistake, and what the executive runs in their place so
// that nothing else fails.
//
// Root must be a behavior declaration (borg/concepts/behavior_declaration.hpp),
// Body a body (borg/concepts/body_type.hpp), Observer an observer
// (borg/concepts/observer.hpp). For each other kind of type the error is a
// static_assert in a class template whose arguments name the type (and,
// for a behavior declaration that lacks a member, the member), with a text
// that says what the type is and what to write instead.
#pragma once

#include <string_view>
#include <type_traits>

#include "borg/declaration_list.hpp"

#include "borg/behavior_declaration.hpp"
#include "borg/concepts/behavior_declaration.hpp"
#include "borg/concepts/body_type.hpp"
#include "borg/concepts/implementation_declaration.hpp"
#include "borg/concepts/observer.hpp"
#include "borg/detail/implementation_hooks.hpp"
#include "borg/expr/terminals.hpp"
#include "borg/fixed_string.hpp"
#include "borg/graph.hpp"
#include "borg/memory_schema.hpp"
#include "borg/trace.hpp"
#include "borg/type_list.hpp"

namespace borg {
template <class Behavior>
struct behavior_spec;
}  // namespace borg

namespace borg::detail {

template <class T>
inline constexpr bool argument_always_false = false;

// ---------------------------------------------------------------- Root

template <class X>
struct executive_root_is_not_a_class {
    static_assert(argument_always_false<X>,
                  "borg executive: the Root argument (this error's template argument) is not a class; "
                  "borg::executive<Root> takes a behavior of the generated header, e.g. "
                  "borg::executive<robot::walk_and_grab>");
};
template <class X>
struct executive_root_is_not_defined {
    static_assert(argument_always_false<X>,
                  "borg executive: the Root argument (this error's template argument) is declared but not "
                  "defined; borg::executive<Root> takes a behavior of the generated header, e.g. "
                  "borg::executive<robot::walk_and_grab> (an implementation's type is not a behavior)");
};
/// ImplementedBehavior: the declaration's `behavior`, when it names it.
template <class X, class ImplementedBehavior>
struct executive_root_is_an_implementation_declaration {
    static_assert(argument_always_false<X>,
                  "borg executive: the Root argument is an implementation declaration, not a behavior (the "
                  "template arguments name the declaration and, when it says, the behavior it implements); "
                  "pass the behavior: borg::executive<robot::walk_and_grab>, not "
                  "borg::executive<robot::walk_and_grab_1_declaration>");
};
template <class X>
struct executive_root_is_a_behavior_spec {
    static_assert(argument_always_false<X>,
                  "borg executive: the Root argument is a borg::behavior_spec (what ab.<behavior>(params) "
                  "gives a child), not a behavior; pass the behavior it names (this error's template "
                  "argument): borg::executive<robot::walk_and_grab>");
};
template <class X>
struct executive_root_is_a_memory_schema {
    static_assert(argument_always_false<X>,
                  "borg executive: the Root argument is a memory schema, not a behavior; pass the behavior "
                  "to run: borg::executive<robot::walk_and_grab> (its memory is the behavior's memory_schema)");
};
template <class X>
struct executive_root_is_a_memory_key {
    static_assert(argument_always_false<X>,
                  "borg executive: the Root argument is a memory key declaration, not a behavior; pass the "
                  "behavior to run: borg::executive<robot::walk_and_grab>");
};
template <class X>
struct executive_root_is_an_implementation {
    static_assert(argument_always_false<X>,
                  "borg executive: the Root argument is an implementation's C++ type (it has update, on_start "
                  "or on_stop), not a behavior; pass the behavior it implements: "
                  "borg::executive<robot::walk_and_grab>, not borg::executive<robot::walk_and_grab_1>");
};
template <class X, fixed_string Member>
struct executive_root_lacks_a_member {
    static_assert(argument_always_false<X>,
                  "borg executive: the Root argument is not a behavior declaration: it lacks the member "
                  "this error's template arguments name; borg::executive<Root> takes a behavior of the "
                  "generated header, e.g. borg::executive<robot::walk_and_grab> (the members are listed in "
                  "borg/behavior_declaration.hpp)");
};
template <class X>
struct executive_root_has_members_of_other_kinds {
    static_assert(argument_always_false<X>,
                  "borg executive: the Root argument is not a behavior declaration: it has the members of "
                  "one, but not of their kinds (params_type a struct, memory_schema a schema with a "
                  "type_list of keys, implementations a non-empty type_list of implementation "
                  "declarations; see borg/behavior_declaration.hpp)");
};

template <class X>
struct implemented_behavior {
    using type = void;
};
template <class X>
    requires requires { typename X::behavior; }
struct implemented_behavior<X> {
    using type = typename X::behavior;
};

template <class X>
inline constexpr bool is_behavior_spec = false;
template <class B>
inline constexpr bool is_behavior_spec<behavior_spec<B>> = true;

/// What X is, when it is not a behavior declaration.
enum class root_problem {
    none, not_a_class, not_defined, behavior_spec, implementation_declaration, memory_key, memory_schema,
    implementation, lacks_name, lacks_params_type, lacks_memory_schema, lacks_postcondition, lacks_exceptions,
    lacks_timeout, lacks_selector, lacks_reward, lacks_retry_next, lacks_implementations, members_of_other_kinds
};

template <class X>
consteval root_problem root_problem_of() {
    if constexpr (behavior_declaration<X>) return root_problem::none;
    else if constexpr (!__is_class(X)) return root_problem::not_a_class;
    else if constexpr (!requires { sizeof(X); }) return root_problem::not_defined;
    else if constexpr (is_behavior_spec<X>) return root_problem::behavior_spec;
    else if constexpr (implementation_declaration<X>) return root_problem::implementation_declaration;
    else if constexpr (memory_key_declaration<X>) return root_problem::memory_key;
    else if constexpr (requires { typename X::keys; }) return root_problem::memory_schema;
    else if constexpr (derivable_class<X> && (may_have_update<X>() || may_have_on_start<X>() || may_have_on_stop<X>()))
        return root_problem::implementation;
    else if constexpr (!requires { X::name; }) return root_problem::lacks_name;
    else if constexpr (!requires { typename X::params_type; }) return root_problem::lacks_params_type;
    else if constexpr (!requires { typename X::memory_schema; }) return root_problem::lacks_memory_schema;
    else if constexpr (!requires { X::postcondition.expression; }) return root_problem::lacks_postcondition;
    else if constexpr (!requires { X::exceptions; }) return root_problem::lacks_exceptions;
    else if constexpr (!requires { X::timeout; }) return root_problem::lacks_timeout;
    else if constexpr (!requires { X::selector; }) return root_problem::lacks_selector;
    else if constexpr (!requires { X::reward; }) return root_problem::lacks_reward;
    else if constexpr (!requires { X::retry_next; }) return root_problem::lacks_retry_next;
    else if constexpr (!requires { typename X::implementations; }) return root_problem::lacks_implementations;
    else return root_problem::members_of_other_kinds;
}

/// `ok` is true; instantiating it is the build error of a Root argument
/// that is not a behavior declaration (a base above, naming X).
template <class X, root_problem Problem = root_problem_of<X>()>
struct root_argument {
    static constexpr bool ok = true;
};
#define BORG_DETAIL_ROOT_ARGUMENT(problem, ...)                      \
    template <class X>                                               \
    struct root_argument<X, root_problem::problem> : __VA_ARGS__ { \
        static constexpr bool ok = true;                             \
    };
BORG_DETAIL_ROOT_ARGUMENT(not_a_class, executive_root_is_not_a_class<X>)
BORG_DETAIL_ROOT_ARGUMENT(not_defined, executive_root_is_not_defined<X>)
BORG_DETAIL_ROOT_ARGUMENT(behavior_spec, executive_root_is_a_behavior_spec<typename X::behavior>)
BORG_DETAIL_ROOT_ARGUMENT(implementation_declaration,
                          executive_root_is_an_implementation_declaration<X, typename implemented_behavior<X>::type>)
BORG_DETAIL_ROOT_ARGUMENT(memory_key, executive_root_is_a_memory_key<X>)
BORG_DETAIL_ROOT_ARGUMENT(memory_schema, executive_root_is_a_memory_schema<X>)
BORG_DETAIL_ROOT_ARGUMENT(implementation, executive_root_is_an_implementation<X>)
BORG_DETAIL_ROOT_ARGUMENT(lacks_name, executive_root_lacks_a_member<X, "name">)
BORG_DETAIL_ROOT_ARGUMENT(lacks_params_type, executive_root_lacks_a_member<X, "params_type">)
BORG_DETAIL_ROOT_ARGUMENT(lacks_memory_schema, executive_root_lacks_a_member<X, "memory_schema">)
BORG_DETAIL_ROOT_ARGUMENT(lacks_postcondition, executive_root_lacks_a_member<X, "postcondition">)
BORG_DETAIL_ROOT_ARGUMENT(lacks_exceptions, executive_root_lacks_a_member<X, "exceptions">)
BORG_DETAIL_ROOT_ARGUMENT(lacks_timeout, executive_root_lacks_a_member<X, "timeout">)
BORG_DETAIL_ROOT_ARGUMENT(lacks_selector, executive_root_lacks_a_member<X, "selector">)
BORG_DETAIL_ROOT_ARGUMENT(lacks_reward, executive_root_lacks_a_member<X, "reward">)
BORG_DETAIL_ROOT_ARGUMENT(lacks_retry_next, executive_root_lacks_a_member<X, "retry_next">)
BORG_DETAIL_ROOT_ARGUMENT(lacks_implementations, executive_root_lacks_a_member<X, "implementations">)
BORG_DETAIL_ROOT_ARGUMENT(members_of_other_kinds, executive_root_has_members_of_other_kinds<X>)
#undef BORG_DETAIL_ROOT_ARGUMENT

/// What the executive runs in place of a Root that is not a behavior (the
/// build has failed already): a behavior that never finishes, with one
/// implementation that does nothing and no memory.
struct placeholder_memory_schema {
    using keys = type_list<>;
};
struct placeholder_params {};
struct placeholder_implementation {};
struct placeholder_implementation_declaration {
    static constexpr std::string_view name = "(none)";
    using type = placeholder_implementation;
    static constexpr bool children_declared = false;
    static constexpr auto children = declarations();
};
struct placeholder_behavior {
    static constexpr std::string_view name = "(not a behavior)";
    static constexpr std::string_view description = "";
    using params_type = placeholder_params;
    using memory_schema = placeholder_memory_schema;
    static constexpr auto postcondition = expr::named_condition{"False", expr::literal<bool>{false}};
    static constexpr auto exceptions = declarations();
    static constexpr double timeout = no_timeout;
    static constexpr selector_kind selector = selector_kind::fixed;
    static constexpr reward_kind reward = reward_kind::success;
    static constexpr unsigned retry_next = 0;
    using implementations = type_list<placeholder_implementation_declaration>;
};

template <bool IsBehavior>
struct checked_root {
    template <class X>
    using type = X;
};
template <>
struct checked_root<false> {
    template <class X>
    using type = placeholder_behavior;
};
/// Whether Root is a behavior whose graph can run: a behavior declaration
/// (else root_argument's error) that does not contain itself (else
/// graph_is_acyclic_v's error, naming the cycle).
template <class Root>
consteval bool root_runs() {
    if constexpr (behavior_declaration<Root>) return graph_is_acyclic_v<Root>;
    else return false;
}
/// Root if it can run, else placeholder_behavior.
template <class Root>
using checked_root_t = typename checked_root<root_runs<Root>()>::template type<Root>;

// ---------------------------------------------------------------- Body

template <class X>
struct executive_body_is_not_an_object_type {
    static_assert(argument_always_false<X>,
                  "borg executive: the Body argument (this error's template argument) is not an object type "
                  "(a reference, a function, an array or void); pass the body's own type: the executive "
                  "keeps a pointer to the body given to its constructor, or owns one");
};
template <class X>
struct executive_body_is_an_observer {
    static_assert(argument_always_false<X>,
                  "borg executive: the Body argument is an observer (it has on_event); the observer is the "
                  "executive's third argument: borg::executive<Root, borg::no_body, Observer> for a graph "
                  "that drives no robot");
};
template <class X>
struct executive_body_is_a_behavior {
    static_assert(argument_always_false<X>,
                  "borg executive: the Body argument is a behavior declaration; the behavior to run is the "
                  "first argument, the body what implementations drive: borg::executive<Root, Body, Observer>");
};

enum class body_problem { none, not_an_object_type, observer, behavior };
template <class X>
consteval body_problem body_problem_of() {
    if constexpr (body_type<X>) return body_problem::none;
    else if constexpr (!std::is_object_v<X> || std::is_array_v<X> || !std::is_destructible_v<X>)
        return body_problem::not_an_object_type;
    else if constexpr (trace_observer<X>) return body_problem::observer;
    else return body_problem::behavior;
}
/// `ok` is true; instantiating it is the build error of a Body argument that is not a body.
template <class X, body_problem Problem = body_problem_of<X>()>
struct body_argument {
    static constexpr bool ok = true;
};
template <class X>
struct body_argument<X, body_problem::not_an_object_type> : executive_body_is_not_an_object_type<X> {
    static constexpr bool ok = true;
};
template <class X>
struct body_argument<X, body_problem::observer> : executive_body_is_an_observer<X> {
    static constexpr bool ok = true;
};
template <class X>
struct body_argument<X, body_problem::behavior> : executive_body_is_a_behavior<X> {
    static constexpr bool ok = true;
};

/// Body, or in place of one that is no object type what it refers to (a
/// reference) or borg::no_body, so that the executive builds.
template <class Body, class NoBody>
using checked_body_t = std::conditional_t<
    std::is_object_v<std::remove_reference_t<Body>> && !std::is_array_v<std::remove_reference_t<Body>> &&
        std::is_destructible_v<std::remove_reference_t<Body>>,
    std::remove_reference_t<Body>, NoBody>;

// ---------------------------------------------------------------- Observer

template <class X>
struct executive_observer_is_not_an_object_type {
    static_assert(argument_always_false<X>,
                  "borg executive: the Observer argument (this error's template argument) is not an object "
                  "type (a reference, a function, an array or void); the executive keeps its observer by "
                  "value (exec.observer()); to collect events elsewhere, give the observer a pointer");
};
template <class X>
struct executive_observer_has_no_on_event {
    static_assert(argument_always_false<X>,
                  "borg executive: the Observer argument (this error's template argument) has no on_event "
                  "that the executive can call with a const borg::trace_event&, so it would receive nothing; "
                  "write void on_event(const borg::trace_event& e), or pass borg::no_observer");
};
template <class X>
struct executive_observer_on_event_returns_a_value {
    static_assert(argument_always_false<X>,
                  "borg executive: the Observer's on_event returns a value, which the executive would drop "
                  "(the template argument names the observer); write void on_event(const borg::trace_event& e)");
};

enum class observer_problem { none, not_an_object_type, no_on_event, on_event_returns_a_value };
template <class X>
consteval observer_problem observer_problem_of() {
    if constexpr (observer<X>) return observer_problem::none;
    else if constexpr (!std::is_object_v<X> || std::is_array_v<X> || !std::is_destructible_v<X>)
        return observer_problem::not_an_object_type;
    else if constexpr (!trace_observer<X>) return observer_problem::no_on_event;
    else return observer_problem::on_event_returns_a_value;
}
/// `ok` is true; instantiating it is the build error of an Observer argument that is not an observer.
template <class X, observer_problem Problem = observer_problem_of<X>()>
struct observer_argument {
    static constexpr bool ok = true;
};
template <class X>
struct observer_argument<X, observer_problem::not_an_object_type> : executive_observer_is_not_an_object_type<X> {
    static constexpr bool ok = true;
};
template <class X>
struct observer_argument<X, observer_problem::no_on_event> : executive_observer_has_no_on_event<X> {
    static constexpr bool ok = true;
};
template <class X>
struct observer_argument<X, observer_problem::on_event_returns_a_value>
    : executive_observer_on_event_returns_a_value<X> {
    static constexpr bool ok = true;
};

/// Observer, or what it refers to, or borg::no_observer (see checked_body_t).
template <class Observer>
using checked_observer_t = std::conditional_t<
    std::is_object_v<std::remove_reference_t<Observer>> && !std::is_array_v<std::remove_reference_t<Observer>> &&
        std::is_destructible_v<std::remove_reference_t<Observer>>,
    std::remove_reference_t<Observer>, no_observer>;

}  // namespace borg::detail
