// borg/memory.hpp - typed facts with time stamps, queried by conditions.
//
//   borg::memory<robot::memory_schema> m;
//   m.write(robot::mem::cup_holding, true, now);       // or m.write<"cup.holding">(true, now)
//   m.value(robot::mem::cup_holding);                  // std::optional<bool>
//   m.holds(borg::isnow(robot::mem::cup_holding == true));
//
// - A key is named by its constant (mem::cup_holding), an object of its
//   declaration (keys::cup_holding{}), or as a template argument
//   (write<keys::cup_holding>(v, t), write<"cup.holding">(v, t)). The
//   first two need no `.template` where the memory's type depends on a
//   template parameter (inside update(auto& ctx)); all are the same call.
// - A write stores the value and its time stamp. Writing a value of the
//   wrong type does not compile; a NaN into a float key, a text longer than
//   a string key's capacity or an integer out of range is refused: the
//   write returns the reason, the old value stays, refused_writes() counts.
// - `m.isnow(e)` holds when e holds on the latest values and every key it
//   reads was written within its freshness: now - stamp <= Key::freshness,
//   where now is the time of the last tick (set_now).
// - `m.wasever(e)` is a latch: after each write to a key that e reads, e is
//   evaluated on the latest values and, if true, the latch stays set. A
//   memory keeps latches for the queries it watches (the executive watches
//   every m.wasever of its behavior graph); Watched lists their types.
// - A key never written is unknown: comparisons with it are false.
// - An array key (`"robot.sonar" = "float[16]"`) holds Key::extent elements,
//   each with its own value and time stamp:
//     m.write(robot::mem::robot_sonar, 2, 0.8, now);   // element 2
//     m.write(robot::mem::robot_sonar, ranges, now);   // elements 0.. of a std::array / std::span / C array
//     m.value(robot::mem::robot_sonar, 2);             // std::optional<double>
//     m.written_at(robot::mem::robot_sonar, 2);        // borg::never if element 2 was not written
//   An index outside 0..extent-1 is refused at a write (refused_index_out_of_range,
//   counted) and reads as never written (value nothing, written_at never); an
//   array key named without an index (write(k, v, t) of one value, value(k))
//   does not compile. In conditions, m.isnow(robot.sonar[i] < 0.4) asks element
//   i's freshness; m.wasever latches re-evaluate after a write to any element.
// Nothing here allocates; the storage is one object of known size.
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <iterator>
#include <limits>
#include <optional>
#include <string_view>
#include <tuple>
#include <type_traits>

#include "borg/attributes.hpp"
#include "borg/expr/queries.hpp"
#include "borg/expr/reads_parameter.hpp"
#include "borg/memory_key_argument.hpp"
#include "borg/memory_schema.hpp"
#include "borg/time.hpp"
#include "borg/detail/in_order.hpp"
#include "borg/detail/time_bound.hpp"
#include "borg/detail/type_list_operations.hpp"
#include "borg/type_list.hpp"

namespace borg {

/// What a write did.
enum class write_status {
    ok,
    refused_nan,           // a NaN into a float key
    refused_too_long,      // a text longer than the key's capacity
    refused_out_of_range,  // an integer that does not fit the key
    refused_index_out_of_range,  // an element outside the array key (or more values than it has)
};

[[nodiscard]] constexpr std::string_view to_string(write_status s) noexcept {
    switch (s) {
        case write_status::ok: return "ok";
        case write_status::refused_nan: return "refused: NaN";
        case write_status::refused_too_long: return "refused: text longer than the key's capacity";
        case write_status::refused_out_of_range: return "refused: integer out of range";
        case write_status::refused_index_out_of_range: return "refused: index outside the array key";
    }
    return "?";
}

namespace detail {

/// Whether a value of type V may be written to a key of type T.
template <class T, class V>
inline constexpr bool writable_as_v = [] {
    using U = std::remove_cvref_t<V>;
    if constexpr (std::is_same_v<T, bool>) return std::is_same_v<U, bool>;
    else if constexpr (std::is_same_v<T, std::int64_t>) return expr::integer_value<U>;
    else if constexpr (std::is_same_v<T, double>) return expr::number_value<U>;
    else if constexpr (is_borg_string_v<T>) return expr::string_value<U> && !std::is_enum_v<U>;
    else if constexpr (std::is_enum_v<T>) return std::is_same_v<U, T>;
    else return false;
}();

template <class List, class T>
struct count_in;
template <class... Ts, class T>
struct count_in<type_list<Ts...>, T> : std::integral_constant<std::size_t, (std::size_t{std::is_same_v<Ts, T>} + ... + 0)> {};

template <class Q, std::size_t N>
struct latch_group {
    using query_type = Q;
    std::array<const Q*, N> queries{};
    std::array<bool, N> latched{};
    std::size_t watched = 0;
};

template <class Watched, class Distinct>
struct latch_groups;
template <class Watched, class... Q>
struct latch_groups<Watched, type_list<Q...>> {
    using type = std::tuple<latch_group<Q, count_in<Watched, Q>::value>...>;
};

template <class T>
struct is_wasever_query : std::false_type {};
template <class E>
struct is_wasever_query<expr::wasever_query<E>> : std::true_type {};

/// The stamp first, so that a one-byte value (bool, an enumeration) and the
/// written flag share the stamp's alignment padding: 16 bytes, not 24.
template <class Key>
struct key_slot {
    seconds written_at = never;  // never: now - never is +inf, so a key never written is never fresh
    typename Key::type value{};
    bool written = false;
};

/// The slot of an array key: each element's value, stamp and whether it
/// was written.
template <class Key>
    requires expr::array_key<Key>
struct key_slot<Key> {
    static constexpr std::size_t extent = Key::extent;
    std::array<typename Key::type, extent> value{};
    std::array<seconds, extent> written_at = [] {
        std::array<seconds, extent> a{};
        for (auto& s : a) s = never;
        return a;
    }();
    std::array<bool, extent> written{};
};

/// A whole array's values: a std::array, a std::span, a C array.
template <class R>
concept element_values = requires(const R& r) {
    { std::size(r) } -> std::convertible_to<std::size_t>;
    r[std::size_t{0}];
};

/// Whether every key of Keys has a positive, finite freshness (what borg-gen
/// accepts).
template <class Keys>
struct freshness_is_valid;
template <class... Keys>
struct freshness_is_valid<type_list<Keys...>>
    : std::bool_constant<((Keys::freshness > 0 && Keys::freshness < std::numeric_limits<double>::infinity()) && ...)> {};

/// The slots of Keys: one base per key, reached by a cast to its type
/// (static_cast<key_slot<K>&>), not a std::tuple: std::get goes through
/// three helpers per read, each copied into every condition that reads the
/// key (cc1plus runs 1.7 % fewer instructions on the N = 100 scaling graph).
template <class Keys>
struct key_slots;
template <class... Keys>
struct key_slots<type_list<Keys...>> {
    struct type : key_slot<Keys>... {};
};

}  // namespace detail

/// The memory of a robot over Schema (the generated memory_schema).
/// Watched: the types of the m.wasever queries it keeps latches for, a type
/// appearing once per query (borg::watched_queries_t computes it for a graph).
template <memory_schema Schema, class Watched = type_list<>>
class memory {
public:
    using schema = Schema;
    using keys = typename Schema::keys;
    static_assert(detail::freshness_is_valid<keys>::value,
                  "borg memory: every memory key's freshness must be a positive, finite number of seconds");

    constexpr memory() noexcept = default;

    // ------------------------------------------------------------ writing

    /// Writes `v` to Key at time `at` (by default the time of the last tick).
    template <class Key, class V>
    constexpr write_status write(const V& v, seconds at) noexcept {
        static_assert(detail::list_contains<keys, Key>::value, "borg memory: the key is not part of this memory's schema");
        if constexpr (!detail::list_contains<keys, Key>::value) {
            return write_status::ok;  // not reached: the build fails above, with that one error
        } else if constexpr (expr::array_key<Key>) {
            return write_array<Key>(v, at);
        } else {
            using T = typename Key::type;
            static_assert(detail::writable_as_v<T, V>,
                          "borg memory: the value written has the wrong type for this key (bool keys take bool, "
                          "int keys integers, float keys numbers, string keys text, enumeration keys that enumeration)");
            auto& slot = static_cast<detail::key_slot<Key>&>(slots_);
            if constexpr (std::is_same_v<T, double>) {
                if (std::isnan(static_cast<double>(v))) return refuse(write_status::refused_nan);
                slot.value = static_cast<double>(v);
            } else if constexpr (std::is_same_v<T, std::int64_t>) {
                using U = std::remove_cvref_t<V>;
                if constexpr (std::is_unsigned_v<U> && sizeof(U) >= sizeof(std::int64_t)) {
                    if (v > static_cast<U>(INT64_MAX)) return refuse(write_status::refused_out_of_range);
                }
                slot.value = static_cast<std::int64_t>(v);
            } else if constexpr (is_borg_string_v<T>) {
                if (!slot.value.assign(std::string_view{v})) return refuse(write_status::refused_too_long);
            } else {
                slot.value = v;
            }
            slot.written_at = at;
            slot.written = true;
            update_latches<Key>();
            return write_status::ok;
        }
    }

    template <class Key, class V>
    constexpr write_status write(const V& v) noexcept {
        return write<Key>(v, now_);
    }

    /// Writes by the key's name as declared: write<"cup.holding">(true, now).
    template <fixed_string Name, class V>
    constexpr write_status write(const V& v, seconds at) noexcept {
        return write<key_named_t<Schema, Name>>(v, at);
    }
    template <fixed_string Name, class V>
    constexpr write_status write(const V& v) noexcept {
        return write<key_named_t<Schema, Name>>(v, now_);
    }

    /// Writes to the key `key` names: write(mem::cup_holding, true, now), or
    /// write(keys::cup_holding{}, true, now). The same write as write<Key>(v, at).
    template <class KeyArg, class V>
    constexpr write_status write(KeyArg key, const V& v, seconds at) noexcept {
        static_assert(memory_key_argument<KeyArg>,
                      "borg memory: the first argument names no memory key; pass the key's constant "
                      "(mem::<key>) or an object of its declaration (keys::<key>{})");
        (void)key;
        if constexpr (memory_key_argument<KeyArg>) return write<key_of_argument_t<KeyArg>>(v, at);
        else return write_status::ok;  // not reached: the build fails above
    }
    template <class KeyArg, class V>
    constexpr write_status write(KeyArg key, const V& v) noexcept {
        static_assert(memory_key_argument<KeyArg>,
                      "borg memory: the first argument names no memory key; pass the key's constant "
                      "(mem::<key>) or an object of its declaration (keys::<key>{})");
        (void)key;
        if constexpr (memory_key_argument<KeyArg>) return write<key_of_argument_t<KeyArg>>(v, now_);
        else return write_status::ok;  // not reached: the build fails above
    }

    /// Writes `v` to element `i` of the array key `key` names, at time
    /// `at`: write(mem::robot_sonar, 2, 0.8, now). An index outside the
    /// array is refused (refused_index_out_of_range); the value is checked
    /// as for a key of the element type.
    template <class KeyArg, class I, class V>
    constexpr write_status write(KeyArg key, I i, const V& v, seconds at) noexcept {
        static_assert(memory_key_argument<KeyArg>,
                      "borg memory: the first argument names no memory key; pass the key's constant "
                      "(mem::<key>) or an object of its declaration (keys::<key>{})");
        (void)key;
        if constexpr (memory_key_argument<KeyArg>) {
            using Key = key_of_argument_t<KeyArg>;
            static_assert(detail::list_contains<keys, Key>::value, "borg memory: the key is not part of this memory's schema");
            static_assert(expr::array_key<Key>,
                          "borg memory: write(key, index, value, t) writes an element of an array key; this key is "
                          "not an array: write(key, value, t)");
            static_assert(expr::integer_value<I>, "borg memory: an array key's index is an integer");
            if constexpr (detail::list_contains<keys, Key>::value && expr::array_key<Key> && expr::integer_value<I>) {
                if (!in_extent<Key>(i)) return refuse(write_status::refused_index_out_of_range);
                const write_status st = store_element<Key>(static_cast<std::size_t>(i), v, at);
                if (st != write_status::ok) return refuse(st);
                update_latches<Key>();
                return write_status::ok;
            } else {
                return write_status::ok;  // not reached: the build fails above
            }
        } else {
            return write_status::ok;  // not reached: the build fails above
        }
    }

    // ------------------------------------------------------------ reading

    /// The latest value of Key, or nothing if it was never written.
    template <class Key>
    [[nodiscard]] constexpr std::optional<typename Key::type> value() const noexcept {
        static_assert(detail::list_contains<keys, Key>::value, "borg memory: the key is not part of this memory's schema");
        static_assert(!expr::array_key<Key>,
                      "borg memory: this is an array key; name an element: value(key, index), written_at(key, index), "
                      "write(key, index, value, t), or write(key, values, t) for all of them");
        if constexpr (detail::list_contains<keys, Key>::value && !expr::array_key<Key>) {
            const auto& slot = static_cast<const detail::key_slot<Key>&>(slots_);
            if (!slot.written) return std::nullopt;
            return slot.value;
        } else {
            return std::nullopt;  // not reached: the build fails above, with that one error
        }
    }
    template <fixed_string Name>
    [[nodiscard]] constexpr auto value() const noexcept {
        return value<key_named_t<Schema, Name>>();
    }
    /// The latest value of the key `key` names: value(mem::cup_holding).
    /// (value<Key>()'s body, not a call of it: the optional passed through
    /// one more function gave GCC other stack slots than value<Key>() does.)
    template <class KeyArg>
    [[nodiscard]] constexpr auto value(KeyArg key) const noexcept {
        static_assert(memory_key_argument<KeyArg>,
                      "borg memory: the first argument names no memory key; pass the key's constant "
                      "(mem::<key>) or an object of its declaration (keys::<key>{})");
        (void)key;
        if constexpr (memory_key_argument<KeyArg>) {
            using Key = key_of_argument_t<KeyArg>;
            static_assert(detail::list_contains<keys, Key>::value, "borg memory: the key is not part of this memory's schema");
            static_assert(!expr::array_key<Key>,
                      "borg memory: this is an array key; name an element: value(key, index), written_at(key, index), "
                      "write(key, index, value, t), or write(key, values, t) for all of them");
            if constexpr (detail::list_contains<keys, Key>::value && !expr::array_key<Key>) {
                const auto& slot = static_cast<const detail::key_slot<Key>&>(slots_);
                if (!slot.written) return std::optional<typename Key::type>{};
                return std::optional<typename Key::type>{slot.value};
            } else {
                return std::optional<typename Key::type>{};  // not reached: the build fails above
            }
        }
    }

    /// When Key was last written (borg::never if it was not).
    template <class Key>
    [[nodiscard]] constexpr seconds written_at() const noexcept {
        static_assert(detail::list_contains<keys, Key>::value, "borg memory: the key is not part of this memory's schema");
        static_assert(!expr::array_key<Key>,
                      "borg memory: this is an array key; name an element: value(key, index), written_at(key, index), "
                      "write(key, index, value, t), or write(key, values, t) for all of them");
        if constexpr (detail::list_contains<keys, Key>::value && !expr::array_key<Key>)
            return static_cast<const detail::key_slot<Key>&>(slots_).written_at;
        else return never;  // not reached: the build fails above, with that one error
    }
    template <fixed_string Name>
    [[nodiscard]] constexpr seconds written_at() const noexcept {
        return written_at<key_named_t<Schema, Name>>();
    }
    /// When the key `key` names was last written: written_at(mem::cup_holding).
    template <class KeyArg>
    [[nodiscard]] constexpr seconds written_at(KeyArg key) const noexcept {
        static_assert(memory_key_argument<KeyArg>,
                      "borg memory: the first argument names no memory key; pass the key's constant "
                      "(mem::<key>) or an object of its declaration (keys::<key>{})");
        (void)key;
        if constexpr (memory_key_argument<KeyArg>) return written_at<key_of_argument_t<KeyArg>>();
        else return never;  // not reached: the build fails above
    }

    /// Element `i` of the array key `key` names: value(mem::robot_sonar, 2);
    /// nothing if it was never written or i is outside the array.
    template <class KeyArg, class I>
    [[nodiscard]] constexpr auto value(KeyArg key, I i) const noexcept {
        static_assert(memory_key_argument<KeyArg>,
                      "borg memory: the first argument names no memory key; pass the key's constant "
                      "(mem::<key>) or an object of its declaration (keys::<key>{})");
        (void)key;
        if constexpr (memory_key_argument<KeyArg>) {
            using Key = key_of_argument_t<KeyArg>;
            static_assert(detail::list_contains<keys, Key>::value, "borg memory: the key is not part of this memory's schema");
            static_assert(expr::array_key<Key>, "borg memory: value(key, index) reads an element of an array key; "
                                                "this key is not an array: value(key)");
            static_assert(expr::integer_value<I>, "borg memory: an array key's index is an integer");
            if constexpr (detail::list_contains<keys, Key>::value && expr::array_key<Key> && expr::integer_value<I>) {
                const auto& slot = static_cast<const detail::key_slot<Key>&>(slots_);
                if (!in_extent<Key>(i) || !slot.written[static_cast<std::size_t>(i)])
                    return std::optional<typename Key::type>{};
                return std::optional<typename Key::type>{slot.value[static_cast<std::size_t>(i)]};
            } else {
                return std::optional<typename Key::type>{};  // not reached: the build fails above
            }
        }
    }

    /// When element `i` of the array key `key` names was last written
    /// (borg::never if it was not, or i is outside the array).
    template <class KeyArg, class I>
    [[nodiscard]] constexpr seconds written_at(KeyArg key, I i) const noexcept {
        static_assert(memory_key_argument<KeyArg>,
                      "borg memory: the first argument names no memory key; pass the key's constant "
                      "(mem::<key>) or an object of its declaration (keys::<key>{})");
        (void)key;
        if constexpr (memory_key_argument<KeyArg>) {
            using Key = key_of_argument_t<KeyArg>;
            static_assert(detail::list_contains<keys, Key>::value, "borg memory: the key is not part of this memory's schema");
            static_assert(expr::array_key<Key>, "borg memory: written_at(key, index) reads an element of an array "
                                                "key; this key is not an array: written_at(key)");
            static_assert(expr::integer_value<I>, "borg memory: an array key's index is an integer");
            if constexpr (detail::list_contains<keys, Key>::value && expr::array_key<Key> && expr::integer_value<I>) {
                if (!in_extent<Key>(i)) return never;
                return static_cast<const detail::key_slot<Key>&>(slots_).written_at[static_cast<std::size_t>(i)];
            } else {
                return never;  // not reached: the build fails above
            }
        } else {
            return never;  // not reached: the build fails above
        }
    }

    /// True when `condition` holds on this memory. It may read memory keys
    /// and use m.isnow / m.wasever; parameters and child statuses need a
    /// behavior and are evaluated by the executive.
    template <expr::condition_node E>
    [[nodiscard]] constexpr bool holds(const E& condition) const noexcept {
        static_assert(expr::boolean_condition<E>, "borg memory: holds() needs a bool condition");
        static_assert(!expr::reads_child_status_v<E>,
                      "borg memory: a child's status is evaluated by the executive, not by the memory");
        return expr::truth(condition, *this);
    }

    // ------------------------------------------------------------ time

    /// The time conditions are evaluated at (the executive sets it each tick).
    constexpr void set_now(seconds now) noexcept { now_ = now; }
    [[nodiscard]] constexpr seconds now() const noexcept { return now_; }

    // ------------------------------------------------------------ reports

    /// How many writes were refused since construction.
    [[nodiscard]] constexpr std::size_t refused_writes() const noexcept { return refused_; }
    /// Why the last refused write was refused (ok if none was).
    [[nodiscard]] constexpr write_status last_refusal() const noexcept { return last_refusal_; }
    /// How many times a wasever query was evaluated that this memory does not watch (it counted as false).
    [[nodiscard]] constexpr std::size_t unwatched_queries() const noexcept { return unwatched_; }

    // ------------------------------------------------------------ what can change

    /// A count of the writes that stored something (one per write call,
    /// an array's whole write one, a refused write none, unless an array
    /// write stored some of its elements; a new watch() counts too): if it
    /// has not moved, no value, stamp or latch has changed. (32 bits:
    /// compared for equality only, a wrap is harmless.)
    [[nodiscard]] constexpr std::uint32_t writes() const noexcept { return writes_; }

    /// The last time up to which every key (and array element) fresh at
    /// `at` stays fresh, with no write: the earliest last_within(stamp,
    /// freshness) among them (+infinity if none is fresh). Between `at` and
    /// that time no m.isnow changes its answer: a key stale at `at` stays
    /// stale as time goes on (now - stamp only grows), and one fresh stays
    /// fresh until then. The executive uses it to skip ticks in which
    /// nothing can change (see borg/executive.hpp).
    [[nodiscard]] constexpr seconds fresh_until(seconds at) const noexcept {
        seconds until = std::numeric_limits<double>::infinity();
        const auto keep = [&](seconds stamp, seconds freshness) {
            if (at - stamp <= freshness) {
                const seconds last = detail::last_within(stamp, freshness);  // inline, a few instructions, mostly
                if (last < until) until = last;
            }
        };
        [&]<class... K>(type_list<K...>) {
            detail::in_order{(fresh_until_of<K>(keep), 0)...};
        }(keys{});
        return until;
    }

    // ------------------------------------------------------------ latches

    /// Keeps a latch for `query` (its address identifies it). False if no
    /// room is left for queries of its type. The latch starts as the query
    /// holds now.
    template <class Q>
    constexpr bool watch(const Q& query) noexcept {
        static_assert(detail::is_wasever_query<Q>::value, "borg memory: watch() takes an m.wasever query");
        static_assert(!expr::reads_parameter_v<Q>,
                      "borg memory: m.wasever(...) cannot read a parameter (self.<name>): its latch is kept by the "
                      "memory for all instances alike; compare the parameter outside m.wasever");
        if constexpr (!detail::list_contains<distinct_watched, Q>::value) {
            static_assert(detail::list_contains<distinct_watched, Q>::value,
                          "borg memory: this memory has no latch for queries of this type; list the query's "
                          "type in the memory's Watched list");
            return false;
        } else {
            auto& group = std::get<group_index<Q>()>(latches_);
            for (std::size_t i = 0; i != group.watched; ++i)
                if (group.queries[i] == &query) return true;
            if (group.watched == group.queries.size()) return false;
            group.queries[group.watched] = &query;
            group.latched[group.watched] = query.holds_now(*this);
            ++group.watched;
            ++writes_;  // a query's answer may change with its new latch: as a write would
            return true;
        }
    }

    // ------------------------------------------------------------ evaluation environment
    // What conditions call (see borg/expr/node.hpp).

    template <class Key>
    [[nodiscard]] BORG_INLINE constexpr expr::maybe<expr::condition_value_t<typename Key::type>> read() const noexcept {
        using V = expr::condition_value_t<typename Key::type>;
        const auto& slot = static_cast<const detail::key_slot<Key>&>(slots_);
        if (!slot.written) return {};
        return expr::known(static_cast<V>(slot.value));
    }

    /// The value of Key, read inside m.isnow(e) once every key e reads is
    /// fresh: a fresh key was written, so it is known.
    template <class Key>
    [[nodiscard]] BORG_INLINE constexpr expr::known_value<expr::condition_value_t<typename Key::type>> read_fresh()
        const noexcept {
        using V = expr::condition_value_t<typename Key::type>;
        return {static_cast<V>(static_cast<const detail::key_slot<Key>&>(slots_).value)};
    }

    /// now - stamp <= Key::freshness: computed at the read, as written, so
    /// that a write is a store of the value and its stamp (a robot writes
    /// sensor values about as often as it ticks). False for a key never
    /// written (its stamp is borg::never) and for a NaN stamp.
    template <class Key>
    [[nodiscard]] BORG_INLINE constexpr bool fresh() const noexcept {
        return now_ - static_cast<const detail::key_slot<Key>&>(slots_).written_at <= Key::freshness;
    }

    /// Element i (< Key::extent: the condition checked it) of the array key Key.
    template <class Key>
    [[nodiscard]] BORG_INLINE constexpr expr::maybe<expr::condition_value_t<typename Key::type>> read_element(
        std::size_t i) const noexcept {
        using V = expr::condition_value_t<typename Key::type>;
        const auto& slot = static_cast<const detail::key_slot<Key>&>(slots_);
        if (!slot.written[i]) return {};
        return expr::known(static_cast<V>(slot.value[i]));
    }

    /// Whether element i (< Key::extent) of the array key Key was written
    /// within Key::freshness.
    template <class Key>
    [[nodiscard]] BORG_INLINE constexpr bool fresh_element(std::size_t i) const noexcept {
        return now_ - static_cast<const detail::key_slot<Key>&>(slots_).written_at[i] <= Key::freshness;
    }

    template <class Q>
    [[nodiscard]] constexpr bool wasever(const Q& query) const noexcept {
        if constexpr (detail::list_contains<distinct_watched, Q>::value) {
            const auto& group = std::get<group_index<Q>()>(latches_);
            for (std::size_t i = 0; i != group.watched; ++i)
                if (group.queries[i] == &query) return group.latched[i];
        }
        ++unwatched_;
        return false;
    }

private:
    using distinct_watched = detail::list_union_t<Watched>;
    using latch_tuple = typename detail::latch_groups<Watched, distinct_watched>::type;

    template <class Q>
    static constexpr std::size_t group_index() noexcept {
        return []<class... D>(type_list<D...>) {
            std::size_t i = 0, found = 0;
            ((std::is_same_v<D, Q> ? (found = i, ++i) : ++i), ...);
            return found;
        }(distinct_watched{});
    }

    template <class Key, class F>
    constexpr void fresh_until_of(F& keep) const noexcept {
        const auto& slot = static_cast<const detail::key_slot<Key>&>(slots_);
        if constexpr (expr::array_key<Key>) {
            for (const seconds stamp : slot.written_at) keep(stamp, Key::freshness);
        } else {
            keep(slot.written_at, Key::freshness);
        }
    }

    /// After each write that may have stored something: counted (writes()),
    /// and the latches of the queries that read Key re-evaluated.
    template <class Key>
    constexpr void update_latches() noexcept {
        ++writes_;
        std::apply(
            [this](auto&... group) {
                (
                    [&](auto& g) {
                        using Q = typename std::remove_reference_t<decltype(g)>::query_type;
                        if constexpr (detail::list_contains<expr::keys_read_t<Q>, Key>::value) {
                            for (std::size_t i = 0; i != g.watched; ++i)
                                if (!g.latched[i] && g.queries[i]->holds_now(*this)) g.latched[i] = true;
                        }
                    }(group),
                    ...);
            },
            latches_);
    }

    template <class Key, class I>
    static constexpr bool in_extent(I i) noexcept {
        if constexpr (std::is_signed_v<I>) {
            if (i < 0) return false;
        }
        return static_cast<std::uint64_t>(i) < Key::extent;
    }

    /// Stores v into element i (< extent) of the array key Key: the checks
    /// of a write to a key of the element type. Counts nothing.
    template <class Key, class V>
    constexpr write_status store_element(std::size_t i, const V& v, seconds at) noexcept {
        using T = typename Key::type;
        static_assert(detail::writable_as_v<T, V>,
                      "borg memory: the value written has the wrong type for this array key's elements (bool "
                      "keys take bool, int keys integers, float keys numbers, enumeration keys that enumeration)");
        auto& slot = static_cast<detail::key_slot<Key>&>(slots_);
        if constexpr (std::is_same_v<T, double>) {
            if (std::isnan(static_cast<double>(v))) return write_status::refused_nan;
            slot.value[i] = static_cast<double>(v);
        } else if constexpr (std::is_same_v<T, std::int64_t>) {
            using U = std::remove_cvref_t<V>;
            if constexpr (std::is_unsigned_v<U> && sizeof(U) >= sizeof(std::int64_t)) {
                if (v > static_cast<U>(INT64_MAX)) return write_status::refused_out_of_range;
            }
            slot.value[i] = static_cast<std::int64_t>(v);
        } else {
            slot.value[i] = v;
        }
        slot.written_at[i] = at;
        slot.written[i] = true;
        return write_status::ok;
    }

    /// All elements at once, from values[0..]: more values than elements
    /// are refused (the first extent are written), a refused element keeps
    /// its old value; the last refusal is returned. One write for the latches.
    template <class Key, class R>
    constexpr write_status write_array(const R& values, seconds at) noexcept {
        static_assert(detail::element_values<R>,
                      "borg memory: this is an array key; write one element, write(key, index, value, t), or all "
                      "of them from a std::array, std::span or C array, write(key, values, t)");
        if constexpr (detail::element_values<R>) {
            const std::size_t n = std::size(values);
            write_status result = write_status::ok;
            for (std::size_t i = 0; i != n && i != Key::extent; ++i) {
                const write_status st = store_element<Key>(i, values[i], at);
                if (st != write_status::ok) result = refuse(st);
            }
            if (n > Key::extent) result = refuse(write_status::refused_index_out_of_range);
            update_latches<Key>();
            return result;
        } else {
            return write_status::ok;  // not reached: the build fails above
        }
    }

    constexpr write_status refuse(write_status why) noexcept {
        ++refused_;
        last_refusal_ = why;
        return why;
    }

    typename detail::key_slots<keys>::type slots_{};
    latch_tuple latches_{};
    seconds now_ = 0;
    std::uint32_t writes_ = 0;
    std::size_t refused_ = 0;
    write_status last_refusal_ = write_status::ok;
    mutable std::size_t unwatched_ = 0;
};

}  // namespace borg
