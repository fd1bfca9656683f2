// borg/detail/implementation_storage.hpp - the bytes a behavior instance keeps its
// running implementation in.
//
// The implementations of a behavior share one piece of storage, the size of
// the largest: at most one is alive. The instance builds it when a run
// starts and destroys it when the run ends; instance_core's alive_ and
// implementation_ say whether one is alive and which, so that the shared
// rare paths need nothing of the storage's type to free it when it is
// trivially destructible. It is what std::variant would do here, without
// the variant's machinery: a graph of a thousand behaviors instantiates one
// per behavior, and each function of it would be compiled a thousand times.
//
//   detail::implementation_storage<Trivial, S0, S1> s;   // room for an S0 or an S1
//   s.build<1>();       // an S1, default-initialized: each member from its initializer (none was alive)
//   s.at<1>();          // the S1 alive
//   s.destroy();        // destroys it (only when Trivial is false: else there is nothing to run)
#pragma once

#include <algorithm>
#include <cstddef>
#include <new>
#include <type_traits>
#include <utility>

#include "borg/detail/type_list_operations.hpp"
#include "borg/type_list.hpp"

namespace borg::detail {

/// Room for one object of one of the types States. Trivial: every State is
/// trivially destructible, and so is the storage (an instance tree of such
/// implementations then needs no destructor code at all).
template <bool Trivial, class... States>
struct implementation_storage {
    static_assert(sizeof...(States) > 0, "borg: a behavior has at least one implementation");
    static constexpr bool trivially_destructible = Trivial;
    template <std::size_t K>
    using type = type_at_t<type_list<States...>, K>;

    /// The K-th state, which must be the one alive.
    template <std::size_t K>
    [[nodiscard]] type<K>& at() noexcept {
        return *__builtin_launder(reinterpret_cast<type<K>*>(bytes));
    }
    template <std::size_t K>
    [[nodiscard]] const type<K>& at() const noexcept {
        return *__builtin_launder(reinterpret_cast<const type<K>*>(bytes));
    }

    /// Builds the K-th state where none is alive, default-initialized: an
    /// implementation_state runs its members' initializers (the user's
    /// object value-initialized, each child's instance its constructor).
    /// Not `{}`: for an aggregate g++ then zeroes the whole object first,
    /// the storage of every child's implementation with it (872 bytes at
    /// each start of walk_and_grab).
    template <std::size_t K>
    type<K>& build() {
        return *::new (static_cast<void*>(bytes)) type<K>;
    }

    // No initializer: the bytes are left alone until a run builds its state.
    alignas(States...) unsigned char bytes[std::max({sizeof(States)...})];
};

/// When a state has a destructor to run, the storage also knows which
/// state is alive (built: K + 1, or 0), so that its own destructor destroys
/// it. (A specialization, not a constrained destructor: clang 14 does not
/// select among those.)
template <class... States>
struct implementation_storage<false, States...> : implementation_storage<true, States...> {
    static constexpr bool trivially_destructible = false;
    template <std::size_t K>
    using type = type_at_t<type_list<States...>, K>;

    implementation_storage() noexcept {}  // user-provided: the bytes stay untouched
    implementation_storage(const implementation_storage&) = delete;
    implementation_storage& operator=(const implementation_storage&) = delete;
    ~implementation_storage() { destroy(); }

    template <std::size_t K>
    type<K>& build() {
        type<K>& made = implementation_storage<true, States...>::template build<K>();
        built = static_cast<unsigned char>(K + 1);
        return made;
    }
    /// Destroys the state alive, if any.
    void destroy() noexcept {
        destroy_in(std::index_sequence_for<States...>{});
        built = 0;
    }

    unsigned char built = 0;

private:
    template <std::size_t... K>
    void destroy_in(std::index_sequence<K...>) noexcept {
        (void)((built == K + 1 ? (this->template at<K>().~type<K>(), true) : false) || ...);
    }
};

/// Whether T, a class, is trivially destructible: a compiler builtin rather
/// than std::is_trivially_destructible_v, which instantiates classes of the
/// standard library for each T (a graph has thousands). Clang has
/// __is_trivially_destructible (and deprecates __has_trivial_destructor from
/// clang 15 on); GCC before 14 has only __has_trivial_destructor. Neither
/// instantiates T itself: sizeof does.
#if defined(__has_builtin)
#if __has_builtin(__is_trivially_destructible)
#define BORG_DETAIL_TRIVIALLY_DESTRUCTIBLE(T) __is_trivially_destructible(T)
#endif
#endif
#ifndef BORG_DETAIL_TRIVIALLY_DESTRUCTIBLE
#define BORG_DETAIL_TRIVIALLY_DESTRUCTIBLE(T) __has_trivial_destructor(T)
#endif
template <class T>
inline constexpr bool trivially_destructible_class_v = sizeof(T) != 0 && BORG_DETAIL_TRIVIALLY_DESTRUCTIBLE(T);
#undef BORG_DETAIL_TRIVIALLY_DESTRUCTIBLE

/// The storage for the states of implementations Is.
template <template <class> class State, class Is>
struct storage_for;
template <template <class> class State, class... I>
struct storage_for<State, type_list<I...>> {
    using type = implementation_storage<(trivially_destructible_class_v<State<I>> && ...), State<I>...>;
};

}  // namespace borg::detail
