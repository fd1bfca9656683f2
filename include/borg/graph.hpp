// borg/graph.hpp - the behavior graph as types: which children each
// implementation has, which behaviors a root reaches, and the build errors
// of a graph that cannot run (a missing implementation type, a behavior
// that contains itself, a child a condition names but an implementation lacks).
#pragma once

#include <cstddef>
#include <string_view>
#include <type_traits>

#include "borg/behavior_declaration.hpp"
#include "borg/expr/wasever_nodes.hpp"
#include "borg/fixed_string.hpp"
#include "borg/detail/graph_walk.hpp"
#include "borg/detail/type_list_operations.hpp"
#include "borg/type_list.hpp"
#include "borg/detail/unqualified.hpp"

namespace borg {

namespace detail {

template <class T, class = void>
struct is_complete : std::false_type {};
template <class T>
struct is_complete<T, std::void_t<decltype(sizeof(T))>> : std::true_type {};

template <class T>
inline constexpr bool dependent_false_v = false;

inline constexpr declaration_list<> no_children{};

}  // namespace detail

/// Fails the build when the C++ type of an implementation listed in
/// behaviors.config is not defined. The template argument names the
/// implementation's declaration (e.g. robot::goto_location_direct_declaration).
template <class ImplementationDeclaration>
struct implementation_type_is_defined {
    static_assert(detail::is_complete<typename ImplementationDeclaration::type>::value,
                  "borg graph: an implementation listed in behaviors.config has no C++ type; define the struct "
                  "named like the implementation (see the declaration in this error's template arguments)");
    static constexpr bool value = true;
};

template <class I>
concept implementation_with_cpp_children = requires { I::type::children; };

/// The child declarations of implementation declaration I: from
/// behaviors.config, or from the C++ type's `static constexpr auto children`.
template <class I>
constexpr const auto& children_of() noexcept {
    static_assert(implementation_type_is_defined<I>::value);
    if constexpr (I::children_declared) {
        static_assert(!implementation_with_cpp_children<I>,
                      "borg graph: an implementation's children are declared both in behaviors.config and in "
                      "its C++ type; keep one");
        return I::children;
    } else if constexpr (implementation_with_cpp_children<I>) {
        return I::type::children;
    } else {
        return detail::no_children;
    }
}

template <class I>
using children_tuple_t = detail::unqualified_t<decltype(children_of<I>())>;

namespace detail {
template <class Tuple>
struct child_behaviors;
template <class... C>
struct child_behaviors<declaration_list<C...>> {
    using type = type_list<typename C::behavior...>;
};
}  // namespace detail

/// The behaviors of I's children, in declared order.
template <class I>
using child_behaviors_t = typename detail::child_behaviors<children_tuple_t<I>>::type;

/// The number of children of I.
template <class I>
inline constexpr std::size_t child_count_v = child_behaviors_t<I>::size;

namespace detail {
/// Whether any of Implementations (a type_list) has children.
template <class Implementations>
struct any_has_children;
template <class... I>
struct any_has_children<type_list<I...>> {
    static constexpr bool value = ((child_count_v<I> != 0) || ...);
};
}  // namespace detail

inline constexpr std::size_t no_such_child = static_cast<std::size_t>(-1);

/// The index of I's child named Name, or no_such_child.
template <class I, fixed_string Name>
constexpr std::size_t child_index() noexcept {
    return children_of<I>().apply([](const auto&... c) {
        std::size_t i = 0, found = no_such_child;
        ((found = (found == no_such_child && c.name == Name.view()) ? i : found, ++i), ...);
        return found;
    });
}

/// Fails the build when a condition of Behavior names child Name that
/// implementation I lacks. The template arguments name all three.
template <class Behavior, class I, fixed_string Name>
struct implementation_has_child {
    static_assert(child_index<I, Name>() != no_such_child,
                  "borg graph: a condition names a child that this implementation does not have (the template "
                  "arguments name the behavior, the implementation and the child)");
    static constexpr bool value = true;
};

namespace detail {
/// The child named Name of implementation I (of behavior B): its
/// `behavior` and that behavior's `params_type`. When I has no such child,
/// implementation_has_child fails the build, naming all three.
template <class B, class I, fixed_string Name, std::size_t K = child_index<I, Name>()>
struct named_child {
    using behavior = type_at_t<child_behaviors_t<I>, K>;
    using params_type = typename behavior::params_type;
};
struct no_child_params {};
template <class B, class I, fixed_string Name>
struct named_child<B, I, Name, no_such_child> {
    static_assert(implementation_has_child<B, I, Name>::value);
    using behavior = void;
    using params_type = no_child_params;  // not reached: the build fails above
};
}  // namespace detail

// ---------------------------------------------------------------- containment

/// Instantiated only when a behavior contains itself: the template
/// arguments are the behavior, the implementation whose child starts it
/// again, and the behaviors on the way.
template <class Behavior, class Implementation, class... Path>
struct behavior_contains_itself {
    static_assert(detail::dependent_false_v<Behavior>,
                  "borg graph: a behavior contains itself, directly or through its children (the template "
                  "arguments name the behavior, the implementation, then the path)");
    static constexpr bool value = false;
};

namespace detail {
template <class B, class... Path>
struct containment_check {
    template <class I, class C>
    static constexpr bool child_ok() {
        if constexpr (__is_same(C, B) || (__is_same(C, Path) || ...))  // (see borg/type_list.hpp)
            return behavior_contains_itself<C, I, Path..., B>::value;
        else
            return containment_check<C, Path..., B>::value;
    }
    template <class I, class... C>
    static constexpr bool children_ok(type_list<C...>) {
        return (child_ok<I, C>() && ...);
    }
    template <class... I>
    static constexpr bool implementations_ok(type_list<I...>) {
        return (children_ok<I>(child_behaviors_t<I>{}) && ...);
    }
    static constexpr bool value = implementations_ok(typename B::implementations{});
};
}  // namespace detail

// ---------------------------------------------------------------- reach

namespace detail {
template <class Impls>
struct all_children;
template <class... I>
struct all_children<type_list<I...>> {
    using type = concat_t<child_behaviors_t<I>...>;
};
/// B and every behavior below it, each once (B first), by a walk that
/// recurses once per level of the graph: the universe of a root that does
/// not list its config's behaviors (a hand-written declaration), once
/// containment_check found no cycle.
template <class B>
struct behaviors_below {
    template <class... C>
    static auto collect(type_list<C...>) -> merge_distinct_t<type_list<B>, typename behaviors_below<C>::type...>;
    using type = decltype(collect(typename all_children<typename B::implementations>::type{}));
};

/// A behavior that names the behaviors of its config (the generated
/// header's `using config_behaviors = behavior_list;`).
template <class B>
concept lists_config_behaviors = requires { typename B::config_behaviors; };

/// The behaviors among which Root's graph is: those of its config, or those
/// a recursive walk finds below a hand-written declaration.
template <class Root>
struct graph_universe {
    using type = typename behaviors_below<Root>::type;
};
template <lists_config_behaviors Root>
struct graph_universe<Root> {
    using type = typename Root::config_behaviors;
};

/// The behaviors of I's children as the walk over a universe sees them:
/// those behaviors.config lists, or those of the C++ type's `children`;
/// none while that type is not defined: a behavior of the config that the
/// root does not reach need not be implemented in the program, and one it
/// reaches fails the build with implementation_type_is_defined's error
/// when its instance is built.
template <class I, int Source = I::children_declared ? 1 : is_complete<typename I::type>::value ? 2 : 0>
struct walked_children {  // 1: from behaviors.config (without the C++ type)
    using type = typename child_behaviors<unqualified_t<decltype(I::children)>>::type;
};
template <class I>
struct walked_children<I, 2> {  // the C++ type's, if it has any
    using type = child_behaviors_t<I>;
};
template <class I>
struct walked_children<I, 0> {
    using type = type_list<>;
};
template <class I>
using walked_children_t = typename walked_children<I>::type;

/// The walk over Root's graph (borg/detail/graph_walk.hpp).
template <class Root>
struct walk_from {
    using universe = typename graph_universe<Root>::type;
    static constexpr std::size_t root = position_in<universe, Root>::value;
    static_assert(root != absent, "borg graph: the root behavior is not in the list of its config's behaviors");
    static constexpr auto value = graph_walk<walked_children_t, graph_universe<Root>>::from(root);
};

template <class Walk, std::size_t... K>
auto first_seen_types(std::index_sequence<K...>)
    -> type_list<type_at_t<typename Walk::universe, Walk::value.first_seen[K]>...>;
template <class Walk, std::size_t... K>
auto below_first_types(std::index_sequence<K...>)
    -> type_list<type_at_t<typename Walk::universe, Walk::value.below_first[K]>...>;
template <class Walk, std::size_t... K>
auto cycle_error(std::index_sequence<K...>) -> behavior_contains_itself<
    type_at_t<typename Walk::universe, Walk::value.cycle[0]>,
    type_at_t<typename type_at_t<typename Walk::universe, Walk::value.cycle[Walk::value.cycle_length - 1]>::implementations,
              Walk::value.through>,
    type_at_t<typename Walk::universe, Walk::value.cycle[K]>...>;
}  // namespace detail

/// Instantiated only when a child's behavior is not one of its config's
/// behaviors (a child declared in C++ with a behavior of another config):
/// the template arguments are the parent behavior and the child's position
/// among its children.
template <class Parent, std::size_t Child>
struct child_behavior_is_not_in_the_config {
    static_assert(detail::dependent_false_v<Parent>,
                  "borg graph: a child's behavior is not declared in the same behaviors.config as its parent (the "
                  "template arguments name the parent and the child's position among its children, counted "
                  "over all its implementations)");
    static constexpr bool value = false;
};

namespace detail {
template <class Root>
constexpr bool graph_can_run() {
    if constexpr (lists_config_behaviors<Root>) {
        using walk = walk_from<Root>;
        if constexpr (walk::value.cycle_length != 0)
            return decltype(cycle_error<walk>(std::make_index_sequence<walk::value.cycle_length>{}))::value;
        else if constexpr (walk::value.stranger_parent != absent)
            return child_behavior_is_not_in_the_config<type_at_t<typename walk::universe, walk::value.stranger_parent>,
                                                       walk::value.stranger_child>::value;
        else
            return true;
    } else {
        return containment_check<Root>::value;  // before the walk: it recurses through the graph
    }
}
}  // namespace detail

/// True, or a build error naming the cycle (or the child of another config).
template <class Root>
inline constexpr bool graph_is_acyclic_v = detail::graph_can_run<Root>();

namespace detail {
template <class Root>
struct graph_lists {
    using walk = walk_from<Root>;
    using first_seen = decltype(first_seen_types<walk>(std::make_index_sequence<walk::value.reached>{}));
    using below_first = decltype(below_first_types<walk>(std::make_index_sequence<walk::value.reached>{}));
};
/// A graph with a cycle (a build error named by graph_is_acyclic_v): Root alone.
template <class Root>
struct no_graph_lists {
    using first_seen = type_list<Root>;
    using below_first = type_list<>;
};
template <class Root>
using graph_lists_t = std::conditional_t<graph_is_acyclic_v<Root>, graph_lists<Root>, no_graph_lists<Root>>;
}  // namespace detail

/// Root and every behavior below it, each once (root first). For a graph
/// with a cycle (a build error named by graph_is_acyclic_v), Root alone.
template <class Root>
using behaviors_in_graph_t = typename detail::graph_lists_t<Root>::first_seen;

/// The same behaviors, each after every behavior below it (empty for a
/// graph with a cycle): the order in which the executive completes their
/// instance types.
template <class Root>
using behaviors_below_first_t = typename detail::graph_lists_t<Root>::below_first;

// ---------------------------------------------------------------- latches

namespace detail {
template <class Tuple>
struct precondition_wasever;
template <class... C>
struct precondition_wasever<declaration_list<C...>> {
    using type = concat_t<expr::wasever_nodes_t<decltype(std::declval<C>().precondition.expression)>...>;
};
template <class Impls>
struct implementations_wasever;
template <class... I>
struct implementations_wasever<type_list<I...>> {
    using type = concat_t<typename precondition_wasever<children_tuple_t<I>>::type...>;
};
template <class Tuple>
struct exceptions_wasever;
template <class... E>
struct exceptions_wasever<const declaration_list<E...>> {  // B::exceptions, a constexpr member
    using type = concat_t<expr::wasever_nodes_t<typename E::expression_type>...>;
};
template <class B>
struct behavior_wasever {
    using type = concat_t<expr::wasever_nodes_t<typename decltype(B::postcondition)::expression_type>,
                                typename exceptions_wasever<decltype(B::exceptions)>::type,
                                typename implementations_wasever<typename B::implementations>::type>;
};
template <class Behaviors>
struct graph_wasever;
template <class... B>
struct graph_wasever<type_list<B...>> {
    using type = concat_t<typename behavior_wasever<B>::type...>;
};
}  // namespace detail

/// The types of every m.wasever query of the graph below Root, once per
/// query object: the Watched list of its memory.
template <class Root>
using watched_queries_t = typename detail::graph_wasever<behaviors_in_graph_t<Root>>::type;

}  // namespace borg
