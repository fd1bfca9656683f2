// borg/expr/queries.hpp - the memory queries m.isnow(e) and m.wasever(e).
//
// m.isnow(e):   e holds on the latest values and every memory key in e was
//               written within its freshness window; for an array key, every
//               element e reads (robot.sonar[2]: element 2 alone), so an
//               index outside the array makes m.isnow false.
// m.wasever(e): e held right after some write since the memory started. The
//               memory keeps one latch per wasever query, updated on each
//               write to a key the query reads, so a fact that was true
//               only between two ticks still counts.
#pragma once

#include <cstddef>
#include <string_view>
#include <type_traits>

#include "borg/attributes.hpp"
#include "borg/detail/type_list_operations.hpp"
#include "borg/expr/node.hpp"

namespace borg::expr {

template <class Query, class E>
constexpr void check_memory_query() noexcept {
    static_assert(__is_same(value_type_of_t<E>, bool),
                  "borg condition: m.isnow(...) and m.wasever(...) need a bool condition inside");
    static_assert(reads_memory_v<E>,
                  "borg condition: m.isnow(...) / m.wasever(...) around something that reads no "
                  "memory key; write the condition without the memory query");
    static_assert(!has_memory_query_v<E>,
                  "borg condition: m.isnow(...) / m.wasever(...) cannot contain another memory query");
    static_assert(!reads_child_status_v<E>,
                  "borg condition: m.isnow(...) / m.wasever(...) cannot contain a child's status; "
                  "put the status check outside the memory query");
}

namespace detail {
/// Whether Key is fresh; an array key's freshness is its elements' (all_elements_fresh).
template <class Key, class Env>
BORG_INLINE constexpr bool key_fresh(const Env& env) noexcept {
    if constexpr (array_key<Key>) return true;
    else return env.template fresh<Key>();
}

template <class Keys>
struct all_fresh;
template <class... Keys>
struct all_fresh<type_list<Keys...>> {
    template <class Env>
    BORG_INLINE static constexpr bool in(const Env& env) noexcept {
        return (key_fresh<Keys>(env) && ...);
    }
};

/// Whether every array element of Elements (memory_element types) is fresh.
template <class Elements>
struct all_elements_fresh;
template <class... Elements>
struct all_elements_fresh<type_list<Elements...>> {
    template <class Env>
    BORG_INLINE static constexpr bool in(const Env& env) noexcept {
        return (Elements::fresh(env) && ...);
    }
};

/// The first key of Keys that is not an array key, or void.
template <class Keys>
struct first_scalar_key {
    using type = void;
};
template <class K, class... Rest>
struct first_scalar_key<type_list<K, Rest...>> {
    using type = std::conditional_t<array_key<K>, typename first_scalar_key<type_list<Rest...>>::type, K>;
};

/// What e in m.isnow(e) is evaluated on once every key e reads is fresh: a
/// fresh key was written, so its value is read without checking that. An
/// environment offers this with read_fresh<Key>() (the memory and the
/// executive's do); on any other, e is evaluated on the environment itself.
template <class Env>
struct fresh_keys_view {
    const Env& env;
    template <class Key>
    BORG_INLINE constexpr auto read() const noexcept {
        return env.template read_fresh<Key>();
    }
    template <class Key>
    BORG_INLINE constexpr auto read_element(std::size_t i) const noexcept {
        return env.template read_element<Key>(i);
    }
    BORG_INLINE constexpr decltype(auto) params() const noexcept { return env.params(); }
};

template <class E, class Env>
BORG_INLINE constexpr bool holds_on_fresh_keys(const E& e, const Env& env) noexcept {
    using K = typename first_scalar_key<keys_read_t<E>>::type;
    if constexpr (!std::is_void_v<K>) {
        if constexpr (requires { env.template read_fresh<K>(); }) return truth(e, fresh_keys_view<Env>{env});
        else return truth(e, env);
    } else {
        // Elements of array keys alone: the view passes their reads through.
        using A = borg::detail::type_at_t<keys_read_t<E>, 0>;
        if constexpr (requires { env.template read_element<A>(std::size_t{}); })
            return truth(e, fresh_keys_view<Env>{env});
        else
            return truth(e, env);
    }
}
}  // namespace detail

/// m.isnow(e)
template <condition_node E>
struct isnow_query {
    static constexpr bool is_condition_node = true;
    using value_type = bool;
    using keys_read = keys_read_t<E>;
    static constexpr bool reads_child_status = false;
    static constexpr bool has_memory_query = true;

    E inner;

    template <class Env>
    BORG_INLINE constexpr bool truth(const Env& env) const noexcept {
        if (!detail::all_fresh<keys_read>::in(env)) [[unlikely]] return false;
        if constexpr (elements_read_t<E>::size != 0) {
            if (!detail::all_elements_fresh<elements_read_t<E>>::in(env)) return false;
        }
        return detail::holds_on_fresh_keys(inner, env);
    }
    template <class Env>
    BORG_INLINE constexpr maybe<bool> eval(const Env& env) const noexcept {
        return known(truth(env));
    }
};

/// m.wasever(e)
template <condition_node E>
struct wasever_query {
    static constexpr bool is_condition_node = true;
    using value_type = bool;
    using keys_read = keys_read_t<E>;
    static constexpr bool reads_child_status = false;
    static constexpr bool has_memory_query = true;

    E inner;

    /// The latch's new value right after a write: e on the latest values.
    template <class Env>
    constexpr bool holds_now(const Env& env) const noexcept {
        return truth(inner, env);
    }

    template <class Env>
    BORG_INLINE constexpr maybe<bool> eval(const Env& env) const noexcept {
        return known(env.wasever(*this));
    }
};

/// The message for m.isnow(x) / m.wasever(x) around a plain C++ value
/// (`isnow(true)`), which is no condition and so reads no memory key.
template <class E>
constexpr void check_memory_query_operand() noexcept {
    static_assert(condition_node<E>,
                  "borg condition: m.isnow(...) / m.wasever(...) around a plain C++ value, which "
                  "reads no memory key; put a condition on a memory key inside, e.g. "
                  "isnow(mem::cup_holding == true)");
}

/// `borg::isnow(mem::cup_holding == true)`
template <class E>
constexpr auto isnow(const E& e) noexcept {
    check_memory_query_operand<E>();
    if constexpr (condition_node<E>) {
        check_memory_query<isnow_query<E>, E>();
        return isnow_query<E>{e};
    }
}

/// `borg::wasever(mem::cup_holding == true)`
template <class E>
constexpr auto wasever(const E& e) noexcept {
    check_memory_query_operand<E>();
    if constexpr (condition_node<E>) {
        check_memory_query<wasever_query<E>, E>();
        return wasever_query<E>{e};
    }
}

}  // namespace borg::expr
