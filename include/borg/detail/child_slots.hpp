// borg/detail/child_slots.hpp - the instances of an implementation's children, side by side.
//
// A flat aggregate with one base per child: child_at<K>(slots) finds the
// K-th by deduction and slots.apply(f) calls f(child0, child1, ...). It is
// what std::tuple would do here, without the tuple's recursive layers,
// which a graph of a thousand behaviors would instantiate a thousand times.
#pragma once

#include <cstddef>
#include <utility>

namespace borg::detail {

template <std::size_t K, class T>
struct child_slot {
    T instance{};
};

template <class Indices, class... T>
struct child_slots_of;
template <std::size_t... K, class... T>
struct child_slots_of<std::index_sequence<K...>, T...> : child_slot<K, T>... {
    static constexpr std::size_t size = sizeof...(T);

    /// f(child0, child1, ...): like std::apply on a tuple.
    template <class F>
    constexpr decltype(auto) apply(F&& f) {
        return std::forward<F>(f)(static_cast<child_slot<K, T>&>(*this).instance...);
    }
    template <class F>
    constexpr decltype(auto) apply(F&& f) const {
        return std::forward<F>(f)(static_cast<const child_slot<K, T>&>(*this).instance...);
    }
};

/// The slots of children of types T...
template <class... T>
using child_slots = child_slots_of<std::index_sequence_for<T...>, T...>;

/// The slots of a Wrap<C> for each C of List (a type_list of behaviors):
/// an implementation's children's instances (Wrap = behavior_instance) or
/// their records (Wrap = detail::behavior_record).
template <template <class> class Wrap, class List>
struct child_slots_for;
template <template <class> class Wrap, template <class...> class L, class... C>
struct child_slots_for<Wrap, L<C...>> {
    using type = child_slots<Wrap<C>...>;
};

/// The K-th child.
template <std::size_t K, class T>
[[nodiscard]] constexpr T& child_at(child_slot<K, T>& slot) noexcept {
    return slot.instance;
}
template <std::size_t K, class T>
[[nodiscard]] constexpr const T& child_at(const child_slot<K, T>& slot) noexcept {
    return slot.instance;
}

}  // namespace borg::detail
