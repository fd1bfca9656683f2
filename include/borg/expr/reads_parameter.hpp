// borg/expr/reads_parameter.hpp - whether a condition reads a parameter (self.p),
// an array element indexed by one included.
#pragma once

#include <type_traits>

#include "borg/expr/operators.hpp"
#include "borg/expr/queries.hpp"

namespace borg::expr {

template <class E>
struct reads_parameter : std::false_type {};
template <fixed_string N, auto M>
struct reads_parameter<parameter<N, M>> : std::true_type {};
template <class Key, class Index>
struct reads_parameter<memory_element<Key, Index>> : reads_parameter<Index> {};
template <class Op, class L, class R>
struct reads_parameter<binary<Op, L, R>> : std::bool_constant<reads_parameter<L>::value || reads_parameter<R>::value> {};
template <class Op, class E>
struct reads_parameter<unary<Op, E>> : reads_parameter<E> {};
template <class E>
struct reads_parameter<isnow_query<E>> : reads_parameter<E> {};
template <class E>
struct reads_parameter<wasever_query<E>> : reads_parameter<E> {};

/// True when `self.<parameter>` appears in E.
template <class E>
inline constexpr bool reads_parameter_v = reads_parameter<borg::detail::unqualified_t<E>>::value;

}  // namespace borg::expr
