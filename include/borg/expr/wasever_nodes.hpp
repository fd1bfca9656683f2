// borg/expr/wasever_nodes.hpp - the m.wasever queries inside a condition:
// their types (for the memory's latches) and a visit of the query objects
// (to register each one's address).
#pragma once

#include "borg/expr/operators.hpp"
#include "borg/expr/queries.hpp"
#include "borg/detail/type_list_operations.hpp"
#include "borg/type_list.hpp"

namespace borg::expr {

/// The types of the m.wasever queries in E, once per occurrence.
template <class E>
struct wasever_nodes {
    using type = type_list<>;
};
template <class Op, class L, class R>
struct wasever_nodes<binary<Op, L, R>> {
    using type = borg::detail::concat_t<typename wasever_nodes<L>::type, typename wasever_nodes<R>::type>;
};
template <class Op, class E>
struct wasever_nodes<unary<Op, E>> {
    using type = typename wasever_nodes<E>::type;
};
template <class E>
struct wasever_nodes<isnow_query<E>> {
    using type = typename wasever_nodes<E>::type;
};
template <class E>
struct wasever_nodes<wasever_query<E>> {
    using type = type_list<wasever_query<E>>;
};
template <class E>
using wasever_nodes_t = typename wasever_nodes<borg::detail::unqualified_t<E>>::type;

namespace detail {
// The nodes of one expression; for_each_wasever below descends only into
// subexpressions that hold a query, so a graph without m.wasever costs nothing.
template <class F, class T>
constexpr void visit_wasever(const literal<T>&, F&) noexcept {}
template <class F, class K>
constexpr void visit_wasever(const memory_key<K>&, F&) noexcept {}
template <class F, class K, class I>
constexpr void visit_wasever(const memory_element<K, I>&, F&) noexcept {}
template <class F, fixed_string N, auto M>
constexpr void visit_wasever(const parameter<N, M>&, F&) noexcept {}
template <class F, fixed_string N, child_query Q>
constexpr void visit_wasever(const child_status<N, Q>&, F&) noexcept {}
template <class F, class Op, class L, class R>
constexpr void visit_wasever(const binary<Op, L, R>& e, F& f) noexcept;
template <class F, class Op, class E>
constexpr void visit_wasever(const unary<Op, E>& e, F& f) noexcept;
template <class F, class E>
constexpr void visit_wasever(const isnow_query<E>& e, F& f) noexcept;
template <class F, class E>
constexpr void visit_wasever(const wasever_query<E>& e, F& f) noexcept {
    f(e);
}
}  // namespace detail

/// Calls f(query) for each m.wasever query object inside e.
template <class E, class F>
constexpr void for_each_wasever(const E& e, F&& f) noexcept {
    if constexpr (wasever_nodes_t<E>::size != 0) detail::visit_wasever(e, f);
}

namespace detail {
template <class F, class Op, class L, class R>
constexpr void visit_wasever(const binary<Op, L, R>& e, F& f) noexcept {
    for_each_wasever(e.lhs, f);
    for_each_wasever(e.rhs, f);
}
template <class F, class Op, class E>
constexpr void visit_wasever(const unary<Op, E>& e, F& f) noexcept {
    for_each_wasever(e.operand, f);
}
template <class F, class E>
constexpr void visit_wasever(const isnow_query<E>& e, F& f) noexcept {
    for_each_wasever(e.inner, f);
}
}  // namespace detail

}  // namespace borg::expr
