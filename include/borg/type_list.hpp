// borg/type_list.hpp - the few type-list operations borg's metaprograms need.
#pragma once

#include <cstddef>
#include <type_traits>

namespace borg {

template <class... Ts>
struct type_list {
    static constexpr std::size_t size = sizeof...(Ts);
};

namespace detail {

template <class List, class T>
struct list_contains;
template <class... Ts, class T>
struct list_contains<type_list<Ts...>, T> : std::bool_constant<(std::is_same_v<Ts, T> || ...)> {};

template <class List, class... Ts>
struct append_unique {
    using type = List;
};
template <class... Have, class T, class... Rest>
struct append_unique<type_list<Have...>, T, Rest...> {
    using with_t = std::conditional_t<list_contains<type_list<Have...>, T>::value, type_list<Have...>,
                                      type_list<Have..., T>>;
    using type = typename append_unique<with_t, Rest...>::type;
};

template <class Acc, class... Lists>
struct list_union {
    using type = Acc;
};
template <class Acc, class... Ts, class... Lists>
struct list_union<Acc, type_list<Ts...>, Lists...> {
    using type = typename list_union<typename append_unique<Acc, Ts...>::type, Lists...>::type;
};

template <class List, std::size_t I>
struct type_at;
template <class T, class... Ts>
struct type_at<type_list<T, Ts...>, 0> {
    using type = T;
};
template <class T, class... Ts, std::size_t I>
struct type_at<type_list<T, Ts...>, I> : type_at<type_list<Ts...>, I - 1> {};

}  // namespace detail

/// The I-th type of List.
template <class List, std::size_t I>
using type_at_t = typename detail::type_at<List, I>::type;

/// True when T is one of the types in List.
template <class List, class T>
inline constexpr bool list_contains_v = detail::list_contains<List, T>::value;

/// The types of all Lists, each once, in first-seen order.
template <class... Lists>
using list_union_t = typename detail::list_union<type_list<>, Lists...>::type;

}  // namespace borg
