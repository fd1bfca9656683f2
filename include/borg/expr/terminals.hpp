// borg/expr/terminals.hpp - the leaves of a condition: literals, memory
// keys, parameters of the behavior (`self.p`), child statuses.
#pragma once

#include <string_view>
#include <type_traits>

#include "borg/attributes.hpp"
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
