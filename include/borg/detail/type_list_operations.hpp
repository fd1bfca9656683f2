// borg/detail/type_list_operations.hpp - the few operations on borg::type_list
// that borg's metaprograms need (type_at_t, list_contains_v, concat_t,
// list_union_t, merge_distinct_t, position_in_v, index_of_v, for_each_type).
//
// None of them recurses once per element: a graph of a thousand behaviors
// gives lists of a thousand types, and an operation that instantiates one
// template per element nested in the next would exceed the compilers'
// instantiation depth (900 on g++) and cost time quadratic in the length.
// Lookups go through overload resolution over indexed bases, concatenation
// through fold expressions of at most sixteen lists, and de-duplication
// through constexpr loops or a set of bases (no address comparisons: those
// are not constant expressions under the sanitizers). Types are compared
// with the compilers' __is_same and __is_base_of (g++ and clang), not
// std::is_same_v and std::is_base_of_v: those instantiate a class of the
// standard library for each pair of types asked about, of which a graph
// has many thousands.
#pragma once

#include <array>
#include <cstddef>
#include <type_traits>
#include <utility>

#include "borg/type_list.hpp"

namespace borg::detail {

/// One base per element: the I-th type of a list, found by deduction.
template <std::size_t I, class T>
struct indexed_type {
    using type = T;
};
template <class Indices, class... Ts>
struct type_index;
template <std::size_t... I, class... Ts>
struct type_index<std::index_sequence<I...>, Ts...> : indexed_type<I, Ts>... {};

template <std::size_t I, class T>
indexed_type<I, T> element_at(const indexed_type<I, T>*);

template <class List, std::size_t I>
struct type_at;
template <class... Ts, std::size_t I>
struct type_at<type_list<Ts...>, I> {
    static_assert(I < sizeof...(Ts), "borg type_list: index out of range");
    using type = typename decltype(element_at<I>(
        static_cast<const type_index<std::index_sequence_for<Ts...>, Ts...>*>(nullptr)))::type;
};

template <class List, class T>
struct list_contains;
template <class... Ts, class T>
struct list_contains<type_list<Ts...>, T> : std::bool_constant<(__is_same(Ts, T) || ...)> {};

/// Concatenation as a fold: type_list<A...> + type_list<B...>.
template <class... A, class... B>
type_list<A..., B...> operator+(type_list<A...>, type_list<B...>);

/// Acc followed by the types of Lists, sixteen lists per step: a fold
/// nests once per list (clang allows 256 levels), and looking lists up by
/// index costs time quadratic in their number (g++ searches every base of
/// an indexed list for each lookup); sixteen per step is neither.
template <class Acc, class... Lists>
struct concat_chunks {
    using type = decltype(Acc{} + (type_list<>{} + ... + Lists{}));
};
template <class Acc, class L0, class L1, class L2, class L3, class L4, class L5, class L6, class L7, class L8,
          class L9, class L10, class L11, class L12, class L13, class L14, class L15, class... Rest>
struct concat_chunks<Acc, L0, L1, L2, L3, L4, L5, L6, L7, L8, L9, L10, L11, L12, L13, L14, L15, Rest...> {
    // the sixteen joined first, so that the (long) accumulated list is copied once per step
    using chunk = decltype(L0{} + L1{} + L2{} + L3{} + L4{} + L5{} + L6{} + L7{} + L8{} + L9{} + L10{} + L11{} +
                           L12{} + L13{} + L14{} + L15{});
    using type = typename concat_chunks<decltype(Acc{} + chunk{}), Rest...>::type;
};

template <class... Lists>
struct concat {
    using type = typename concat_chunks<type_list<>, Lists...>::type;
};

/// type_list<T> when Keep, else type_list<>.
template <bool Keep, class T>
struct kept_if {
    using type = type_list<>;
};
template <class T>
struct kept_if<true, T> {
    using type = type_list<T>;
};

/// The positions of the first occurrence of each type of Ts, in order
/// (for short lists: it asks is_same for every pair).
template <class... Ts>
struct first_occurrences {
    template <class T>
    static constexpr std::size_t first_index() noexcept {
        constexpr bool same[] = {__is_same(T, Ts)...};
        std::size_t i = 0;
        while (!same[i]) ++i;
        return i;
    }
    static constexpr auto compute() noexcept {
        constexpr std::size_t n = sizeof...(Ts);
        constexpr std::size_t firsts[] = {first_index<Ts>()...};
        struct result_t {
            std::array<std::size_t, n> at{};
            std::size_t count = 0;
        } r{};
        for (std::size_t i = 0; i != n; ++i)
            if (firsts[i] == i) r.at[r.count++] = i;
        return r;
    }
    static constexpr auto value = compute();
};

template <class List>
struct unique;
template <>
struct unique<type_list<>> {
    using type = type_list<>;
};
template <class... Ts>
struct unique<type_list<Ts...>> {
    using firsts = first_occurrences<Ts...>;
    template <std::size_t... K>
    static auto pick(std::index_sequence<K...>)
        -> type_list<typename type_at<type_list<Ts...>, firsts::value.at[K]>::type...>;
    using type = decltype(pick(std::make_index_sequence<firsts::value.count>{}));
};

/// A set of distinct types, asked with __is_base_of(type_tag<T>, type_set<...>).
template <class T>
struct type_tag {};
template <class... Ts>
struct type_set : type_tag<Ts>... {};

/// Acc followed by the types of Lists not seen before. Acc and each list
/// hold distinct types (the lists of a graph's behaviors do), so a type is
/// checked against the set of those kept, never against its neighbours.
template <class Acc, class... Lists>
struct merge_distinct {
    using type = Acc;
};
template <class... A, class... B, class... Rest>
struct merge_distinct<type_list<A...>, type_list<B...>, Rest...> {
    using kept = typename concat_chunks<type_list<>,
                                        typename kept_if<!__is_base_of(type_tag<B>, type_set<A...>), B>::type...>::type;
    using type = typename merge_distinct<decltype(type_list<A...>{} + kept{}), Rest...>::type;
};

/// The position of T among the types of an indexed list (type_index), or
/// `absent` when T is not one of them: a derived-to-base conversion is a
/// better match than the conversion to const void*.
inline constexpr std::size_t absent = static_cast<std::size_t>(-1);
template <class T, std::size_t I>
std::integral_constant<std::size_t, I> position_among(const indexed_type<I, T>*);
template <class T>
std::integral_constant<std::size_t, absent> position_among(const void*);

/// position_in<List, T>::value (a std::integral_constant's: no variable
/// whose mangled name spells the list, see position_in_v).
template <class List, class T>
struct position_in;
template <class... Ts, class T>
struct position_in<type_list<Ts...>, T>
    : decltype(position_among<T>(static_cast<const type_index<std::index_sequence_for<Ts...>, Ts...>*>(nullptr))) {};

/// The I-th type of List.
template <class List, std::size_t I>
using type_at_t = typename type_at<List, I>::type;

/// True when T is one of the types in List.
template <class List, class T>
inline constexpr bool list_contains_v = list_contains<List, T>::value;

/// The types of all Lists in order, repetitions kept.
template <class... Lists>
using concat_t = typename concat<Lists...>::type;

/// The types of all Lists, each once, in first-seen order.
template <class... Lists>
using list_union_t = typename unique<concat_t<Lists...>>::type;

/// The types of Lists, each once, in first-seen order, when each list's
/// types are distinct: linear where list_union_t is quadratic.
template <class... DistinctLists>
using merge_distinct_t = typename merge_distinct<type_list<>, DistinctLists...>::type;

/// Calls f(std::type_identity<T>{}) for each T of List, in order. Not a
/// fold expression: a fold over a thousand types nests a thousand levels
/// deep, beyond what clang accepts.
template <class... T, class F>
constexpr void for_each_type(type_list<T...>, F&& f) {
    if constexpr (sizeof...(T) != 0) {
        const bool done[] = {(f(std::type_identity<T>{}), true)...};
        (void)done;
    }
}

/// The position of T in List, whose types are distinct, or absent. A
/// variable per list and type, whose mangled name spells the list: for
/// short lists (a behavior's implementations). For the long ones (a
/// graph's behaviors, a memory's keys) position_in<List, T>::value and
/// list_contains<List, T>::value name no variable of their own; g++
/// spends time quadratic in a name's length mangling it.
template <class List, class T>
inline constexpr std::size_t position_in_v = position_in<List, T>::value;

/// The position of T in List, whose types are distinct (a build error if T
/// is not in it).
template <class List, class T>
constexpr std::size_t index_of_present() noexcept {
    static_assert(position_in_v<List, T> != absent, "borg type_list: the type is not in the list");
    return position_in_v<List, T>;
}
template <class List, class T>
inline constexpr std::size_t index_of_v = index_of_present<List, T>();

}  // namespace borg::detail
