// borg/one_of.hpp - storage for at most one object of one of several types.
//
// What a behavior instance keeps its running implementation in: the
// implementations of a behavior share one piece of storage, the size of the
// largest, and at most one of them is alive. It does what the instance needs
// of std::variant and no more (no copies, no visitation machinery), because
// a graph instantiates one per behavior and a graph may have a thousand.
//
//   borg::one_of<A, B> s;       // empty: s.index() == 0
//   A& a = s.emplace<0>();      // value-initialized A; s.index() == 1
//   s.get_if<1>();              // nullptr: B is not the one alive
//   s.reset();                  // A destroyed; empty again
#pragma once

#include <algorithm>
#include <cstddef>
#include <new>
#include <type_traits>
#include <utility>

#include "borg/type_list.hpp"

namespace borg {

namespace detail {
/// The storage and the index of the object alive (0: none).
template <class... Ts>
struct one_of_data {
    template <std::size_t K>
    using type = type_at_t<type_list<Ts...>, K>;

    /// Destroys the object alive, if any (nothing to run when every type is
    /// trivially destructible: the index alone says the storage is free).
    void reset() noexcept {
        if constexpr (!(std::is_trivially_destructible_v<Ts> && ...)) {
            if (active != 0) destroy(std::index_sequence_for<Ts...>{});
        }
        active = 0;
    }
    template <std::size_t... K>
    void destroy(std::index_sequence<K...>) noexcept {
        (void)((active == K + 1 ? (__builtin_launder(reinterpret_cast<type<K>*>(storage))->~type<K>(), true) : false) ||
               ...);
    }

    // No initializers: the default constructors of one_of_data and
    // one_of_base stay trivial (no code per instantiation); one_of's sets
    // `active`, and the storage is left alone.
    alignas(Ts...) unsigned char storage[std::max({sizeof(Ts)...})];
    unsigned char active;
};

/// Trivially destructible when all Ts are (then a tree of instances of
/// such implementations needs no destructor code at all); otherwise the
/// destructor destroys the object alive. (A base, not a constrained
/// destructor: clang 14 does not select among those.)
template <bool Trivial, class... Ts>
struct one_of_base : one_of_data<Ts...> {};
template <class... Ts>
struct one_of_base<false, Ts...> : one_of_data<Ts...> {
    one_of_base() noexcept = default;
    one_of_base(const one_of_base&) = delete;
    one_of_base& operator=(const one_of_base&) = delete;
    ~one_of_base() { this->reset(); }
};
}  // namespace detail

template <class... Ts>
class one_of : detail::one_of_base<(std::is_trivially_destructible_v<Ts> && ...), Ts...> {
    static_assert(sizeof...(Ts) > 0, "borg one_of: at least one type");
    static_assert(sizeof...(Ts) < 255, "borg one_of: at most 254 types");

public:
    /// index() of an empty one_of.
    static constexpr std::size_t empty = 0;

    template <std::size_t K>
    using type = type_at_t<type_list<Ts...>, K>;

    // User-provided, so that value-initializing a one_of (as an instance's
    // member, inside its parent's implementation state) leaves the storage
    // alone rather than zeroing the whole subtree's bytes at every start.
    one_of() noexcept { this->active = 0; }
    one_of(const one_of&) = delete;
    one_of& operator=(const one_of&) = delete;

    /// 0 when empty, K + 1 when the K-th type is alive.
    [[nodiscard]] std::size_t index() const noexcept { return this->active; }

    /// Destroys the object alive, if any, and value-initializes a K-th type.
    template <std::size_t K>
    type<K>& emplace() noexcept(std::is_nothrow_default_constructible_v<type<K>>) {
        this->reset();
        // type<K>{}: value-initialized, except that an aggregate (such as an
        // implementation_state) is initialized member by member rather than
        // first zeroed whole.
        auto* made = ::new (static_cast<void*>(this->storage)) type<K>{};
        this->active = static_cast<unsigned char>(K + 1);
        return *made;
    }

    /// Destroys the object alive, if any.
    using detail::one_of_data<Ts...>::reset;

    // The accesses below use __builtin_launder (what std::launder is on g++
    // and clang) rather than std::launder: one function template fewer
    // instantiated per implementation state, of which a graph has thousands.

    /// The K-th type's object, which must be the one alive (index() == K + 1).
    template <std::size_t K>
    [[nodiscard]] type<K>& get() noexcept {
        return *__builtin_launder(reinterpret_cast<type<K>*>(this->storage));
    }

    /// The K-th type's object if it is the one alive, else nullptr.
    template <std::size_t K>
    [[nodiscard]] type<K>* get_if() noexcept {
        return this->active == K + 1 ? __builtin_launder(reinterpret_cast<type<K>*>(this->storage)) : nullptr;
    }
    template <std::size_t K>
    [[nodiscard]] const type<K>* get_if() const noexcept {
        return this->active == K + 1 ? __builtin_launder(reinterpret_cast<const type<K>*>(this->storage)) : nullptr;
    }
};

}  // namespace borg
