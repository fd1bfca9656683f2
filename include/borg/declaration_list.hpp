// borg/declaration_list.hpp - a behavior's exceptions and an implementation's
// children: a fixed list of constants of distinct types.
//
//   static constexpr auto exceptions = borg::declarations(named_condition{...}, ...);
//   static constexpr auto children = borg::children(borg::declare_child<...>(...), ...);
//
//   borg::declaration_list<A, B>::size            2
//   borg::declaration_at<1>(list)                the B
//   list.apply([](const auto&... d) { ... })     every one, in order
//   list.for_each([](const auto& d) { ... })     the same, one call each
//
// A flat aggregate with one base per element, built and read without
// recursion or overload sets: a generated header holds one per behavior
// and one per implementation with children, and a tuple library's
// constructors (constraints checked for every element type) were most of
// the time a compiler took to read a header of a thousand behaviors.
#pragma once

#include <cstddef>
#include <utility>

#include "borg/detail/in_order.hpp"

namespace borg {

namespace detail {
template <std::size_t K, class T>
struct declaration_item {
    T value;
};
template <class Indices, class... T>
struct declaration_items;
template <std::size_t... K, class... T>
struct declaration_items<std::index_sequence<K...>, T...> : declaration_item<K, T>... {};
}  // namespace detail

/// The declarations T... in order (an aggregate: built by borg::declarations).
template <class... T>
struct declaration_list : detail::declaration_items<std::index_sequence_for<T...>, T...> {
    static constexpr std::size_t size = sizeof...(T);

    /// f(first, second, ...).
    template <class F>
    constexpr decltype(auto) apply(F&& f) const {
        return apply_in(std::forward<F>(f), std::index_sequence_for<T...>{});
    }

    /// f(d) for each declaration d, in order.
    template <class F>
    constexpr void for_each(F&& f) const {
        apply([&](const auto&... d) { detail::in_order{(f(d), 0)...}; });  // not a fold: borg/detail/in_order.hpp
    }

private:
    template <class F, std::size_t... K>
    constexpr decltype(auto) apply_in(F&& f, std::index_sequence<K...>) const {
        return std::forward<F>(f)(static_cast<const detail::declaration_item<K, T>&>(*this).value...);
    }
};

/// The list of `d...`, in order.
template <class... T>
constexpr declaration_list<T...> declarations(const T&... d) noexcept {
    return {{{d}...}};
}

/// The K-th declaration of a list (found among its bases by deduction).
template <std::size_t K, class T>
constexpr const T& declaration_at(const detail::declaration_item<K, T>& item) noexcept {
    return item.value;
}

}  // namespace borg
