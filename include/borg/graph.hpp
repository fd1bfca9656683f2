// borg/graph.hpp - the behavior graph as types: which children each
// implementation has, which behaviors a root reaches, and the build errors
// of a graph that cannot run (a missing implementation type, a behavior
// that contains itself, a child a condition names but an implementation lacks).
#pragma once

#include <cstddef>
#include <string_view>
#include <type_traits>

#include <boost/hana/tuple.hpp>
#include <boost/hana/unpack.hpp>

#include "borg/behavior_declaration.hpp"
#include "borg/expr/wasever_nodes.hpp"
#include "borg/fixed_string.hpp"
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

inline constexpr boost::hana::tuple<> no_children{};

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
struct child_behaviors<boost::hana::tuple<C...>> {
    using type = type_list<typename C::behavior...>;
};
}  // namespace detail

/// The behaviors of I's children, in declared order.
template <class I>
using child_behaviors_t = typename detail::child_behaviors<children_tuple_t<I>>::type;

/// The number of children of I.
template <class I>
inline constexpr std::size_t child_count_v = child_behaviors_t<I>::size;

inline constexpr std::size_t no_such_child = static_cast<std::size_t>(-1);

/// The index of I's child named Name, or no_such_child.
template <class I, fixed_string Name>
constexpr std::size_t child_index() noexcept {
    return boost::hana::unpack(children_of<I>(), [](const auto&... c) {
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

/// True, or a build error naming the cycle.
template <class Root>
inline constexpr bool graph_is_acyclic_v = detail::containment_check<Root>::value;

// ---------------------------------------------------------------- reach

namespace detail {
template <class Impls>
struct all_children;
template <class... I>
struct all_children<type_list<I...>> {
    using type = concat_t<child_behaviors_t<I>...>;
};
/// B and every behavior below it, each once (B first). One instantiation
/// per behavior, whatever the number of its instances.
template <class B>
struct behaviors_below {
    template <class... C>
    static auto collect(type_list<C...>) -> merge_distinct_t<type_list<B>, typename behaviors_below<C>::type...>;
    using type = decltype(collect(typename all_children<typename B::implementations>::type{}));
};
}  // namespace detail

/// Root and every behavior below it, each once (root first). For a graph
/// with a cycle (a build error named by graph_is_acyclic_v), Root alone.
template <class Root>
using behaviors_in_graph_t = typename std::conditional_t<graph_is_acyclic_v<Root>, detail::behaviors_below<Root>,
                                                         std::type_identity<type_list<Root>>>::type;

// ---------------------------------------------------------------- latches

namespace detail {
template <class Tuple>
struct precondition_wasever;
template <class... C>
struct precondition_wasever<boost::hana::tuple<C...>> {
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
struct exceptions_wasever<const boost::hana::tuple<E...>> {  // B::exceptions, a constexpr member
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
