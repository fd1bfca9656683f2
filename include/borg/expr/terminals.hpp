// borg/expr/terminals.hpp - the leaves of a condition: literals, memory
// keys, elements of array keys, parameters of the behavior (`self.p`),
// child statuses.
//
// An array key (`"robot.sonar" = "float[16]"`) is no value by itself: a
// condition reads one element of it, `mem::robot_sonar[borg::index<2>]` (a
// constant index, checked against the extent at compile time) or
// `mem::robot_sonar[self.side]` (an int parameter or an int memory key,
// checked when the condition is evaluated: an index outside 0..extent-1
// reads as an element never written, so comparisons with it are false and
// m.isnow / m.wasever of them do not hold). Each element has its own time
// stamp: inside m.isnow, the element read must be fresh, not the array.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string_view>
#include <type_traits>

#include "borg/attributes.hpp"
#include "borg/detail/type_list_operations.hpp"
#include "borg/expr/node.hpp"
#include "borg/fixed_string.hpp"

namespace borg::expr {

/// A constant: `true`, `5`, `0.3`, `'cup'`, `location::kitchen`.
template <class T>
struct literal {
    static constexpr bool is_condition_node = true;
    using value_type = T;
    using keys_read = type_list<>;
    static constexpr bool reads_child_status = false;
    static constexpr bool has_memory_query = false;

    T value;

    template <class Env>
    BORG_INLINE constexpr known_value<T> eval(const Env&) const noexcept {
        return {value};
    }
};

/// The latest value of a memory key. Key is a key declaration:
/// `name` (fixed_string), `type`, `freshness` (seconds); see memory_schema.hpp.
template <class Key>
struct memory_key {
    static constexpr bool is_condition_node = true;
    using key = Key;
    using value_type = condition_value_t<typename Key::type>;
    using keys_read = type_list<Key>;
    static constexpr bool reads_child_status = false;
    static constexpr bool has_memory_query = false;

    /// maybe<value_type>, or known_value<value_type> where the environment
    /// knows the key was written (a fresh key inside m.isnow).
    template <class Env>
    BORG_INLINE constexpr auto eval(const Env& env) const noexcept {
        return env.template read<Key>();
    }
};

/// A constant index into an array key: `borg::index<2>`.
template <std::int64_t I>
struct index_literal {
    static constexpr bool is_condition_node = true;
    static constexpr std::int64_t value = I;
    using value_type = std::int64_t;
    using keys_read = type_list<>;
    static constexpr bool reads_child_status = false;
    static constexpr bool has_memory_query = false;

    template <class Env>
    BORG_INLINE constexpr known_value<std::int64_t> eval(const Env&) const noexcept {
        return {I};
    }
};

/// A build error naming the key and the index when I is outside Key's
/// elements: `array_index_in_range<robot::keys::robot_sonar, 16>()`.
template <class Key, std::int64_t I>
constexpr bool array_index_in_range() noexcept {
    constexpr bool in_range = I >= 0 && static_cast<std::uint64_t>(I) < Key::extent;
    static_assert(in_range,
                  "borg condition: the constant index is outside the array key (0 to extent - 1; the key and "
                  "the index are the template arguments of this array_index_in_range)");
    return in_range;
}

/// Element Index of the array key Key: `mem::robot_sonar[borg::index<2>]`,
/// `mem::robot_sonar[self.side]`. Index is a node without state (a
/// borg::index<I>, a parameter, an int memory key), so the element is known
/// by its type: m.isnow checks the freshness of each element type it reads.
template <class Key, class Index>
struct memory_element {
    static constexpr bool is_condition_node = true;
    using key = Key;
    using index_type = Index;
    using value_type = condition_value_t<typename Key::type>;
    using keys_read = borg::detail::list_union_t<type_list<Key>, keys_read_t<Index>>;
    using elements_read = type_list<memory_element>;
    static constexpr bool reads_child_status = false;
    static constexpr bool has_memory_query = false;

    /// The element's position, false when the index is unknown or outside
    /// 0..extent-1.
    template <class Env>
    BORG_INLINE static constexpr bool position(const Env& env, std::size_t& at) noexcept {
        const auto i = Index{}.eval(env);
        if (!i.known || i.value < 0 || static_cast<std::uint64_t>(i.value) >= Key::extent) return false;
        at = static_cast<std::size_t>(i.value);
        return true;
    }

    template <class Env>
    BORG_INLINE constexpr maybe<value_type> eval(const Env& env) const noexcept {
        std::size_t at = 0;
        if (!position(env, at)) return {};
        return env.template read_element<Key>(at);
    }

    /// Whether the element read was written within Key's freshness (what
    /// m.isnow asks of it); false for an index outside the array.
    template <class Env>
    BORG_INLINE static constexpr bool fresh(const Env& env) noexcept {
        std::size_t at = 0;
        return position(env, at) && env.template fresh_element<Key>(at);
    }
};

/// What may stand as an array key's index: borg::index<I>, a parameter,
/// a memory key (their value types are checked where they are used).
template <class T>
struct is_index_node : std::false_type {};
template <std::int64_t I>
struct is_index_node<index_literal<I>> : std::true_type {};
template <class K>
struct is_index_node<memory_key<K>> : std::bool_constant<!array_key<K>> {};

/// A plain C++ integer as an index cannot be checked when the condition is
/// built; this names the two spellings that can.
template <class T>
inline constexpr bool plain_integer_index_v = false;

/// The constant of an array key, `mem::robot_sonar`: not a value itself,
/// only its elements are (operator[]).
template <array_key Key>
struct memory_key<Key> {
    using key = Key;
    static constexpr std::size_t extent = Key::extent;

    /// A constant index, checked against the extent: mem::robot_sonar[borg::index<2>].
    template <std::int64_t I>
    constexpr auto operator[](index_literal<I>) const noexcept {
        (void)array_index_in_range<Key, I>();  // its static_assert names Key and I
        return memory_element<Key, index_literal<I>>{};
    }
    /// An index computed when the condition is evaluated: an int parameter
    /// (self.side) or an int memory key.
    template <condition_node Index>
    constexpr auto operator[](const Index&) const noexcept {
        static_assert(std::is_same_v<value_type_of_t<Index>, std::int64_t>,
                      "borg condition: an array key's index must be an int (a parameter or memory key of type "
                      "int, or borg::index<I>)");
        static_assert(is_index_node<Index>::value,
                      "borg condition: an array key's index is borg::index<I>, an int parameter or an int memory "
                      "key, not an expression");
        return memory_element<Key, Index>{};
    }
    /// A plain integer: refused, because its range could not be checked at compile time.
    template <class T>
        requires(integer_value<T> || boolean_value<T>)
    constexpr auto operator[](const T&) const noexcept {
        static_assert(plain_integer_index_v<T>,
                      "borg condition: index an array key by a constant borg::index<I> (checked at compile "
                      "time), an int parameter or an int memory key, not by a plain C++ integer");
        return memory_element<Key, index_literal<0>>{};
    }
};

/// A parameter of the behavior the condition belongs to (`self.location`):
/// Member is a pointer to a member of the behavior's parameter struct.
template <fixed_string Name, auto Member>
struct parameter;

template <fixed_string Name, class Params, class T, T Params::*Member>
struct parameter<Name, Member> {
    static constexpr bool is_condition_node = true;
    static constexpr std::string_view name = Name.view();
    using params_type = Params;
    using value_type = condition_value_t<T>;
    using keys_read = type_list<>;
    static constexpr bool reads_child_status = false;
    static constexpr bool has_memory_query = false;

    template <class Env>
    BORG_INLINE constexpr maybe<value_type> eval(const Env& env) const noexcept {
        constexpr bool own_params = std::is_same_v<std::remove_cvref_t<decltype(env.params())>, Params>;
        static_assert(own_params,
                      "borg condition: 'self.<parameter>' is evaluated for a behavior whose "
                      "parameter struct is not the one the parameter belongs to");
        static_assert(!std::is_same_v<value_type, std::string_view> ||
                          std::is_lvalue_reference_v<decltype(env.params())>,
                      "borg condition: env.params() must return a reference to the parameter "
                      "struct; a string parameter is read as a view into it");
        if constexpr (own_params) return known(static_cast<value_type>(env.params().*Member));
        else return {};
    }
};

template <fixed_string Name, auto Member>
struct is_index_node<parameter<Name, Member>> : std::true_type {};

/// Which status of a child a condition asks about.
enum class child_query { finished, failed, running };

/// What an evaluation environment reports of a child.
struct child_state {
    bool running = false;
    bool finished = false;
    bool failed = false;
};

/// `grab.finished()`: the status of the child named Name of the running
/// implementation. Which children exist is checked where the condition is
/// bound to a behavior's implementations.
template <fixed_string Name, child_query Query>
struct child_status {
    static constexpr bool is_condition_node = true;
    static constexpr std::string_view child_name = Name.view();
    static constexpr child_query query = Query;
    using value_type = bool;
    using keys_read = type_list<>;
    static constexpr bool reads_child_status = true;
    static constexpr bool has_memory_query = false;

    /// The one flag asked, from an environment that answers it alone (the
    /// executive's does), else from child().
    template <class Env>
    BORG_INLINE constexpr bool truth(const Env& env) const noexcept {
        if constexpr (requires { env.template child_is<Name, Query>(); }) return env.template child_is<Name, Query>();
        else return eval(env).value;
    }

    template <class Env>
    BORG_INLINE constexpr maybe<bool> eval(const Env& env) const noexcept {
        const child_state s = env.template child<Name>();
        if constexpr (Query == child_query::finished) return known(s.finished);
        else if constexpr (Query == child_query::failed) return known(s.failed);
        else return known(s.running);
    }
};

/// `borg::child<"grab">.finished()` and the other spellings of the seed.
template <fixed_string Name>
struct child_ref {
    constexpr child_status<Name, child_query::finished> finished() const noexcept { return {}; }
    constexpr child_status<Name, child_query::finished> is_finished() const noexcept { return {}; }
    constexpr child_status<Name, child_query::failed> failed() const noexcept { return {}; }
    constexpr child_status<Name, child_query::failed> is_failed() const noexcept { return {}; }
    constexpr child_status<Name, child_query::running> running() const noexcept { return {}; }
    constexpr child_status<Name, child_query::running> is_running() const noexcept { return {}; }
};

}  // namespace borg::expr
