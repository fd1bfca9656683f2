// borg/detail/instance_environment.hpp - what a condition sees while it is
// evaluated for a running instance: the memory, the behavior's parameters
// and the running implementation's children; and which part of that a
// condition is given (condition_env_t).
#pragma once

#include "borg/attributes.hpp"
#include "borg/detail/child_slots.hpp"
#include "borg/detail/implementation_state.hpp"
#include "borg/detail/instance_core.hpp"
#include "borg/detail/unqualified.hpp"
#include "borg/expr/reads_parameter.hpp"
#include "borg/expr/terminals.hpp"
#include "borg/fixed_string.hpp"
#include "borg/graph.hpp"
#include "borg/status.hpp"

namespace borg::detail {

/// What a condition that reads only memory sees: the memory's keys and
/// latches. One type per memory type, so that all behaviors with the same
/// such condition share its code; instance_environment is one, and more.
template <class Memory>
struct memory_environment {
    const Memory& memory;

    template <class Key>
    [[nodiscard]] BORG_INLINE constexpr auto read() const noexcept {
        return memory.template read<Key>();
    }
    template <class Key>
    [[nodiscard]] BORG_INLINE constexpr auto read_fresh() const noexcept {
        return memory.template read_fresh<Key>();
    }
    template <class Key>
    [[nodiscard]] BORG_INLINE constexpr bool fresh() const noexcept {
        return memory.template fresh<Key>();
    }
    template <class Key>
    [[nodiscard]] BORG_INLINE constexpr auto read_element(std::size_t i) const noexcept {
        return memory.template read_element<Key>(i);
    }
    template <class Key>
    [[nodiscard]] BORG_INLINE constexpr bool fresh_element(std::size_t i) const noexcept {
        return memory.template fresh_element<Key>(i);
    }
    template <class Q>
    [[nodiscard]] BORG_INLINE constexpr bool wasever(const Q& q) const noexcept {
        return memory.wasever(q);
    }
};

/// What a condition sees while it is evaluated for an instance of B running
/// implementation I: the memory, B's parameters, and I's children.
template <class Memory, class B, class I>
struct instance_environment : memory_environment<Memory> {
    using memory_type = Memory;
    const typename B::params_type& parameters;
    const implementation_state<I>& state;

    [[nodiscard]] constexpr const typename B::params_type& params() const noexcept { return parameters; }

    template <fixed_string Name>
    [[nodiscard]] constexpr expr::child_state child() const noexcept {
        static_assert(implementation_has_child<B, I, Name>::value);
        if constexpr (child_index<I, Name>() != no_such_child) {
            return child_at<child_index<I, Name>()>(state.children).child_state();
        } else {
            return {};
        }
    }
    /// One question of child(): whether the child is finished, failed or
    /// running, read from its status alone (what a condition's child status asks).
    template <fixed_string Name, expr::child_query Query>
    [[nodiscard]] BORG_INLINE constexpr bool child_is() const noexcept {
        static_assert(implementation_has_child<B, I, Name>::value);
        if constexpr (child_index<I, Name>() != no_such_child) {
            const instance_core& c = child_at<child_index<I, Name>()>(state.children);
            if constexpr (Query == expr::child_query::finished) return c.status() == status::finished;
            else if constexpr (Query == expr::child_query::failed) return c.failed();
            else return c.status() == status::running;
        } else {
            return false;
        }
    }
};

/// condition_env_t's answer: one class per answer, not a std::conditional_t
/// per behavior and condition.
template <bool MemoryAlone>
struct condition_env_of {
    template <class Env>
    using type = const memory_environment<typename Env::memory_type>&;
};
template <>
struct condition_env_of<false> {
    template <class Env>
    using type = const Env&;
};

/// What `condition` is evaluated on, given the environment Env of an
/// instance: its memory part alone when it reads neither a parameter nor a
/// child, so that all behaviors with the same condition share its code;
/// else Env (an instance_environment: its memory_type is the Memory). The
/// tick evaluates `c.holds(static_cast<condition_env_t<Env, C>>(env))`: a
/// cast to a base, not a function, so that nothing is compiled per behavior
/// and condition to choose.
template <class Env, class Condition>
using condition_env_t = typename condition_env_of<
    !expr::reads_parameter_v<typename unqualified_t<Condition>::expression_type> &&
    !expr::reads_child_status_v<typename unqualified_t<Condition>::expression_type>>::template type<Env>;

}  // namespace borg::detail
