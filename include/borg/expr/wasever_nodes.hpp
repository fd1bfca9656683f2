// borg/expr/wasever_nodes.hpp - the m.wasever queries inside a condition:
// their types (for the memory's latches) and a visit of the query objects
// (to register each one's address).
#pragma once

#include "borg/expr/operators.hpp"
#include "borg/expr/queries.hpp"
#include "borg/type_list.hpp"

namespace borg::expr {

namespace detail {
template <class... Lists>
struct concat {
    using type = type_list<>;
};
template <class... A>
struct concat<type_list<A...>> {
    using type = type_list<A...>;
};
template <class... A, class... B, class... Rest>
struct concat<type_list<A...>, type_list<B...>, Rest...> {
    using type = typename concat<type_list<A..., B...>, Rest...>::type;
};
}  // namespace detail

/// Concatenation of type lists, keeping repetitions.
template <class... Lists>
using concat_t = typename detail::concat<Lists...>::type;

/// The types of the m.wasever queries in E, once per occurrence.
template <class E>
struct wasever_nodes {
    using type = type_list<>;
};
template <class Op, class L, class R>
struct wasever_nodes<binary<Op, L, R>> {
    using type = concat_t<typename wasever_nodes<L>::type, typename wasever_nodes<R>::type>;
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
using wasever_nodes_t = typename wasever_nodes<std::remove_cvref_t<E>>::type;

/// Calls f(query) for each m.wasever query object inside e.
template <class F, class T>
constexpr void for_each_wasever(const literal<T>&, F&&) noexcept {}
template <class F, class K>
constexpr void for_each_wasever(const memory_key<K>&, F&&) noexcept {}
template <class F, fixed_string N, auto M>
constexpr void for_each_wasever(const parameter<N, M>&, F&&) noexcept {}
template <class F, fixed_string N, child_query Q>
constexpr void for_each_wasever(const child_status<N, Q>&, F&&) noexcept {}
template <class F, class Op, class L, class R>
constexpr void for_each_wasever(const binary<Op, L, R>& e, F&& f) noexcept {
    for_each_wasever(e.lhs, f);
    for_each_wasever(e.rhs, f);
}
template <class F, class Op, class E>
constexpr void for_each_wasever(const unary<Op, E>& e, F&& f) noexcept {
    for_each_wasever(e.operand, f);
}
template <class F, class E>
constexpr void for_each_wasever(const isnow_query<E>& e, F&& f) noexcept {
    for_each_wasever(e.inner, f);
}
template <class F, class E>
constexpr void for_each_wasever(const wasever_query<E>& e, F&& f) noexcept {
    f(e);
}

}  // namespace borg::expr
