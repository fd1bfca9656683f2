// borg/instance.hpp - one behavior instance of the graph and its tick.
//
// An instance holds its status, flags and deadline (instance_core, the same
// class for every behavior), and what depends on its behavior: its
// parameters and the state of its running implementation, i.e. the user's
// implementation object and the instances of its children. Out of the
// tick's way, in a tree of its own, is its record: name, number, start time
// and failure reasons (compact records, see failure_list in
// borg/status.hpp; reasons() gives a failure_view), see
// borg/detail/instance_record.hpp. The implementations of one behavior share
// storage (borg/detail/implementation_storage.hpp): only one runs at a time.
//
// The tick of a running instance (see README "The tick"):
//   1. postcondition true -> finished: running children are stopped, the
//      selector is told the outcome.
//   2. elapsed > timeout -> failed flag (reason: timeout).
//   3. an exception true -> failed flag (reason: its text); stopped if the
//      parent asked stop_in_case_of_exception.
//   4. children in declared order: an idle child whose precondition holds
//      is started and ticked; running ones are ticked (depth first).
//   5. the implementation's update(ctx), if it has one.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <string_view>
#include <type_traits>
#include <utility>

#include "borg/attributes.hpp"
#include "borg/detail/behavior_record.hpp"
#include "borg/detail/implementation_hook_forms.hpp"
#include "borg/detail/implementation_hooks.hpp"
#include "borg/detail/similar_hook_name_check.hpp"
#include "borg/detail/implementation_state.hpp"
#include "borg/detail/implementation_storage.hpp"
#include "borg/detail/in_order.hpp"
#include "borg/detail/instance_core.hpp"
#include "borg/detail/instance_environment.hpp"
#include "borg/detail/type_list_operations.hpp"
#include "borg/detail/unqualified.hpp"
#include "borg/graph.hpp"
#include "borg/select/outcome.hpp"
#include "borg/status.hpp"
#include "borg/trace.hpp"

namespace borg {

template <class B, class I, class RT>
class implementation_context;

template <class Behavior>
class behavior_instance : public detail::instance_core {
    // A parent starts, stops and names its children through the rare paths
    // of instance_core directly, with the child's steps.
    template <class>
    friend class behavior_instance;

public:
    using behavior = Behavior;
    using params_type = typename Behavior::params_type;
    using implementations = typename Behavior::implementations;
    static constexpr std::size_t implementation_count = implementations::size;
    static_assert(implementation_count <= 64, "borg: a behavior has at most 64 implementations");
    static_assert(Behavior::timeout > 0,  // no_timeout is +infinity
                  "borg: a behavior's timeout must be a positive number of seconds, or borg::no_timeout");
    static constexpr std::size_t exception_count =
        detail::unqualified_t<decltype(Behavior::exceptions)>::size;
    static_assert(exception_count < detail::max_failure_table, "borg: a behavior has at most 239 exceptions");
    /// The timeout (if B has one), each exception, and four set_failed reasons.
    using reasons_type = failure_list<detail::failure_capacity_v<Behavior>>;
    /// Where the instance's name, number, start time and reasons are kept.
    using record_type = detail::behavior_record<Behavior>;

    /// Bound to its record by its parent, or by the executive for the root.
    constexpr behavior_instance() noexcept {}
    behavior_instance(const behavior_instance&) = delete;
    behavior_instance& operator=(const behavior_instance&) = delete;

    // ------------------------------------------------------------ what anyone may ask
    // (and what instance_core answers: state, failed, name, id, started_at, ...)

    /// Why the failed flag is set: each reason once, in the order it happened.
    [[nodiscard]] constexpr failure_view reasons() const noexcept {
        return record().reasons.view(detail::failure_table_v<Behavior>.data());
    }
    [[nodiscard]] constexpr const params_type& params() const noexcept { return params_; }
    [[nodiscard]] static constexpr const std::array<std::string_view, implementation_count>&
    implementation_names() noexcept {
        return detail::implementation_names_v<Behavior>;
    }

    // ------------------------------------------------------------ what the parent does

    /// Its record is `r` (the executive's, for the root).
    constexpr void bind(record_type& r) noexcept { instance_core::bind(r); }
    constexpr void init(std::string_view name, const params_type& p, bool stop_on_exception,
                        std::uint32_t id) noexcept {
        name_it(name, stop_on_exception, id);
        params_ = p;
    }
    constexpr void set_params(const params_type& p) noexcept { params_ = p; }
    /// Moves the start time (the executive's first tick fixes the root's).
    constexpr void restart_clock(seconds at) noexcept { start_clock(at, Behavior::timeout); }

    // The rare paths are instance_core's, shared by all behaviors (see
    // borg/detail/instance_core.hpp); these only hand it B's steps and selector.

    /// Chooses an implementation with B's selector and runs it.
    template <class RT>
    BORG_COLD void start(RT& rt) {
        start_run(rt, access(rt));
    }

    /// Stops this instance, its running children first. A stop with the
    /// failed flag teaches the selector a failure; one without teaches nothing.
    template <class RT>
    BORG_COLD void stop(RT& rt, std::string_view why) {
        stop_run(rt, access(rt), why);
    }

    /// Back to idle, so that it starts again when its precondition holds.
    template <class RT>
    BORG_COLD void restart(RT& rt) {
        stop_run(rt, access(rt), "restarted");
        become_idle();
        record().reasons.clear();
        rt.note_change();  // a finished or stopped instance is idle again: no event says so
    }

    /// Sets the failed flag with a reason.
    template <class RT>
    BORG_COLD void set_failed(RT& rt, failure_reason::kind_t kind, std::string_view text) {
        fail(rt, kind, text);
    }

    /// One tick of this instance, which must be running (status() ==
    /// status::running; the caller tests it, see the top of this file).
    template <class RT>
    void tick(RT& rt) {
        if constexpr (implementation_count == 1)  // running: the one implementation is alive
            tick_running(rt, state_.template at<0>(), std::make_index_sequence<child_count_v<detail::type_at_t<implementations, 0>>>{},
                         std::make_index_sequence<exception_count>{});
        else
            with_implementation([&](auto& st) {
                using I = typename detail::unqualified_t<decltype(st)>::declaration;
                tick_running(rt, st, std::make_index_sequence<child_count_v<I>>{},
                             std::make_index_sequence<exception_count>{});
            });
    }

    /// Calls f(instance, depth) for this instance and those below it.
    template <class F>
    void for_each(F& f, std::size_t depth) const {
        f(*this, depth);
        with_implementation([&](const auto& st) {
            st.children.apply([&](const auto&... child) { detail::in_order{(child.for_each(f, depth + 1), 0)...}; });
        });
    }

    /// True; its use instantiates B's steps and tick for runtime RT (see
    /// detail::instance_code_instantiated below).
    template <class RT>
    static constexpr bool code_instantiated() noexcept {
        (void)&steps<RT>;
        (void)&behavior_instance::tick<RT>;
        return true;
    }

    /// The state of the running implementation, if it is I.
    template <class I>
    [[nodiscard]] detail::implementation_state<I>* state_of() noexcept {
        constexpr std::size_t k = detail::index_of_v<implementations, I>;
        return alive_ && implementation_ == k ? &state_.template at<k>() : nullptr;
    }

private:
    using storage_type = typename detail::storage_for<detail::implementation_state, implementations>::type;

    /// The code of exception K in B's table of reasons
    /// (detail::failure_table_v): that of the first exception with its text
    /// (two with one text are one reason, as their texts are).
    template <std::size_t K>
    static constexpr std::uint8_t exception_code = [] {
        constexpr const auto& table = detail::failure_table_v<Behavior>;
        std::size_t k = 1;
        while (table[k] != table[1 + K]) ++k;
        return static_cast<std::uint8_t>(k);
    }();

    [[nodiscard]] constexpr record_type& record() noexcept { return static_cast<record_type&>(*record_); }
    [[nodiscard]] constexpr const record_type& record() const noexcept { return static_cast<const record_type&>(*record_); }

    /// B's steps for the shared rare paths, where B's selector is, and this
    /// instance's retry_state (if B retries).
    template <class RT>
    detail::behavior_access<RT> access(RT& rt) noexcept {
        if constexpr (may_retry) return {&steps<RT>, &rt.template selector<Behavior>(), &retry_};
        else return {&steps<RT>, &rt.template selector<Behavior>(), nullptr};
    }

    template <class RT>
    using selector_type = detail::unqualified_t<decltype(std::declval<RT&>().template selector<Behavior>())>;

    /// The steps (each compiled once per behavior, called through `steps`).
    template <class RT>
    static void emplace_chosen(instance_core& core, RT& rt) {
        auto& i = static_cast<behavior_instance&>(core);
        i.record().reasons.clear();
        // one implementation: no dispatch, and one function fewer per behavior
        if constexpr (implementation_count == 1)
            i.template build_state<0>(rt);
        else
            i.emplace_implementation(rt, std::make_index_sequence<implementation_count>{});
    }
    static void reset_state(instance_core& core) noexcept { static_cast<behavior_instance&>(core).state_.destroy(); }

    /// The running implementation's on_start(ctx) (OnStart) or on_stop(ctx), if it has one.
    template <class RT, bool OnStart>
    static void call_hook(instance_core& core, RT& rt) {
        auto& i = static_cast<behavior_instance&>(core);
        i.with_implementation([&](auto& st) {
            using I = typename detail::unqualified_t<decltype(st)>::declaration;
            if constexpr (OnStart ? detail::may_have_on_start_v<typename I::type> : detail::may_have_on_stop_v<typename I::type>) {
                implementation_context<Behavior, I, RT> ctx{i, st, rt};
                // a build error if the hook exists but cannot be called so (borg/detail/implementation_hook_forms.hpp)
                if constexpr (OnStart) {
                    if constexpr (detail::on_start_hook<typename I::type, decltype(ctx)>::call)
                        st.implementation.on_start(ctx);
                } else {
                    if constexpr (detail::on_stop_hook<typename I::type, decltype(ctx)>::call)
                        st.implementation.on_stop(ctx);
                }
            }
        });
    }

    /// retry_next needs a retry allowed and another implementation to try.
    static constexpr bool may_retry = Behavior::retry_next != 0 && implementation_count > 1;
    static constexpr bool any_implementation_may_have_on_start = detail::any_may_have_on_start<implementations>::value;
    static constexpr bool any_implementation_may_have_on_stop = detail::any_may_have_on_stop<implementations>::value;

    // One function per behavior and implementation: the steps of the tick
    // over the children (C) and the exceptions (E) as folds, not helper
    // templates (each would be compiled once more per behavior), nor generic
    // lambdas (g++ compiles a lambda in a member template of
    // a class template much more slowly).
    template <class RT, class I, std::size_t... C, std::size_t... E>
    void tick_running(RT& rt, detail::implementation_state<I>& st, std::index_sequence<C...>, std::index_sequence<E...>) {
        using memory_type = detail::unqualified_t<decltype(rt.memory())>;
        using env_type = detail::instance_environment<memory_type, Behavior, I>;
        const env_type env{{rt.memory()}, params_, st};

        // 1. postcondition
        if (Behavior::postcondition.holds(
                static_cast<detail::condition_env_t<env_type, decltype(Behavior::postcondition)>>(env))) {
            end_run(rt, access(rt), run_end::finished, {});
            return;
        }
        // 2. timeout
        if constexpr (Behavior::timeout != no_timeout) {
            if (times_out(rt.now())) fail(rt, std::uint8_t{0});
            if constexpr (RT::skips_quiet_ticks) rt.note_deadline(deadline_);  // when a quiet spell must end
        }
        // 3. exceptions: each that holds sets the failed flag with its text
        bool exception = false;
        ((detail::exception_v<Behavior, E>.holds(
              static_cast<detail::condition_env_t<env_type, decltype(detail::exception_v<Behavior, E>)>>(env))
              ? (exception = true, fail(rt, exception_code<E>))
              : void()),
         ...);
        if (exception && stop_on_exception_) {
            stop_run(rt, access(rt), "exception");
            return;
        }
        if constexpr (may_retry) {
            if (failed_ && retries_left_ != 0 && retry_run(rt, access(rt))) return;  // the check inline: the retry is cold
        }
        // 4. children, in declared order: a running one is ticked; an idle
        //    one starts when its precondition holds, and is ticked if it runs
        //    (one call of each child's tick, so that it is inlined here;
        //    in_order rather than a fold: borg/detail/in_order.hpp)
        detail::in_order{((static_cast<detail::child_slot_t<I, C>&>(st.children).instance.status() == status::running ||
                  (static_cast<detail::child_slot_t<I, C>&>(st.children).instance.status() == status::idle &&
                   detail::child_declaration_v<I, C>.precondition.holds(
                       static_cast<detail::condition_env_t<env_type, decltype(detail::child_declaration_v<I, C>.precondition)>>(env)) &&
                   // started through the shared rare path with the child's steps;
                   // ticked if it runs (a selector may refuse to choose)
                   (static_cast<detail::child_slot_t<I, C>&>(st.children)
                        .instance.start_run(rt, static_cast<detail::child_slot_t<I, C>&>(st.children).instance.access(rt)),
                    static_cast<detail::child_slot_t<I, C>&>(st.children).instance.status() == status::running))
              ? static_cast<detail::child_slot_t<I, C>&>(st.children).instance.tick(rt)
              : void()), 0)...};
        // 5. update (a build error if it exists but cannot be called so, or
        //    if a member is named like a hook misspelt: borg/detail/implementation_hook_forms.hpp,
        //    borg/detail/similar_hook_name_check.hpp)
        static_assert(detail::names_near_hooks_checked<typename I::type>::ok);
        if constexpr (detail::may_have_update_v<typename I::type>) {
            implementation_context<Behavior, I, RT> ctx{*this, st, rt};
            if constexpr (detail::update_hook<typename I::type, decltype(ctx)>::call) st.implementation.update(ctx);
        }
    }

    /// Stops the running implementation's children, if one runs.
    template <class RT>
    static void stop_children(instance_core& core, RT& rt, std::string_view why) {
        auto& i = static_cast<behavior_instance&>(core);
        if constexpr (implementation_count == 1) {  // as in emplace_chosen
            if (i.alive_)
                stop_children_of(rt, i.state_.template at<0>(), why,
                                 std::make_index_sequence<child_count_v<detail::type_at_t<implementations, 0>>>{});
        } else {
            i.stop_children_in(rt, why, std::make_index_sequence<implementation_count>{});
        }
    }
    template <class RT, std::size_t... K>
    void stop_children_in(RT& rt, std::string_view why, std::index_sequence<K...>) {
        if (!alive_) return;
        ((implementation_ == K ? stop_children_of(rt, state_.template at<K>(), why,
                                             std::make_index_sequence<child_count_v<detail::type_at_t<implementations, K>>>{})
                          : void()),
         ...);
    }
    template <class RT, class I, std::size_t... K>
    static void stop_children_of([[maybe_unused]] RT& rt, [[maybe_unused]] detail::implementation_state<I>& st,
                                 [[maybe_unused]] std::string_view why, std::index_sequence<K...>) {
        // through the shared rare path, with each child's steps
        detail::in_order{(static_cast<detail::child_slot_t<I, K>&>(st.children)
             .instance.stop_run(rt, static_cast<detail::child_slot_t<I, K>&>(st.children).instance.access(rt), why), 0)...};
    }

    /// The chosen implementation's state, its children initialized from their declarations.
    template <class RT, std::size_t... K>
    void emplace_implementation(RT& rt, std::index_sequence<K...>) {
        (void)((implementation_ == K ? (build_state<K>(rt), true) : false) || ...);
    }
    /// Builds the state of implementation K and its children's records, each
    /// child bound to its record, named and numbered.
    template <std::size_t K, class RT>
    void build_state(RT& rt) {
        using I = detail::type_at_t<implementations, K>;
        if constexpr (child_count_v<I> == 0) {
            (void)state_.template build<K>();
        } else {
            init_children(rt, state_.template build<K>(), record().children.template build<K>(),
                          std::make_index_sequence<child_count_v<I>>{});
        }
    }
    template <class RT, class I, std::size_t... C>
    static void init_children(RT& rt, detail::implementation_state<I>& st, detail::implementation_record<I>& records,
                              std::index_sequence<C...>) {
        // what bind() and init() do, written here (no init compiled per child)
        detail::in_order{(static_cast<detail::child_slot_t<I, C>&>(st.children)
              .instance.bind(static_cast<detail::child_record_slot_t<I, C>&>(records).instance),
          static_cast<detail::child_slot_t<I, C>&>(st.children)
              .instance.name_it(detail::child_declaration_v<I, C>.name, detail::child_declaration_v<I, C>.stop_on_exception,
                                rt.next_id()),
          static_cast<detail::child_slot_t<I, C>&>(st.children).instance.params_ = detail::child_declaration_v<I, C>.params, 0)...};
    }

    /// f(state) for the running implementation's state, if one runs.
    template <class F>
    void with_implementation(F&& f) {
        visit_implementation(*this, f, std::make_index_sequence<implementation_count>{});
    }
    template <class F>
    void with_implementation(F&& f) const {
        visit_implementation(*this, f, std::make_index_sequence<implementation_count>{});
    }
    template <class Self, class F, std::size_t... K>
    static void visit_implementation(Self& self, F& f, std::index_sequence<K...>) {
        if (!self.alive_) return;
        (void)((self.implementation_ == K ? (f(self.state_.template at<K>()), true) : false) || ...);
    }

    // A step that no implementation of B needs is null, and not instantiated.
    template <class RT, bool OnStart>
    static constexpr auto hook_step() noexcept {
        if constexpr (OnStart ? any_implementation_may_have_on_start : any_implementation_may_have_on_stop)
            return &call_hook<RT, OnStart>;
        else
            return static_cast<void (*)(instance_core&, RT&)>(nullptr);
    }
    template <class RT>
    static constexpr auto stop_children_step() noexcept {
        if constexpr (detail::any_has_children<implementations>::value) return &stop_children<RT>;
        else return static_cast<void (*)(instance_core&, RT&, std::string_view)>(nullptr);
    }

    static constexpr auto reset_step() noexcept {  // null: alive_ alone frees the storage
        if constexpr (storage_type::trivially_destructible) return static_cast<void (*)(instance_core&) noexcept>(nullptr);
        else return &reset_state;
    }

    /// B's steps, for the rare paths of instance_core.
    template <class RT>
    static constexpr detail::behavior_steps<RT> steps{
        implementation_count,
        Behavior::retry_next,
        Behavior::timeout,
        &emplace_chosen<RT>,
        hook_step<RT, true>(),
        hook_step<RT, false>(),
        stop_children_step<RT>(),
        reset_step(),
        &detail::erased_selector<selector_type<RT>>::choose,
        &detail::erased_selector<selector_type<RT>>::record,
    };

    /// What a behavior that does not retry keeps of its tries: nothing.
    struct no_retry_state {};

    // What the tick reads (the core, the parameters, the running
    // implementation with its children's instances); the rest is the record.
    params_type params_{};
    storage_type state_;  // the running implementation's state (see borg/detail/implementation_storage.hpp)
    [[no_unique_address]] std::conditional_t<may_retry, detail::retry_state, no_retry_state> retry_{};
};

namespace detail {
/// Completes the instance and record types of each behavior of List, in
/// order. Given the behaviors below each one first
/// (behaviors_below_first_t), no instance or record type is completed
/// inside another's (an instance holds its children's, a record their
/// records), so that the depth of a graph costs no template instantiation
/// depth: a chain of a thousand behaviors compiles.
template <class List>
struct instance_types_completed;
template <class... B>
struct instance_types_completed<type_list<B...>> {
    static constexpr std::array<std::size_t, 1 + sizeof...(B)> sizes{
        0, (sizeof(behavior_instance<B>) + sizeof(behavior_record<B>))...};  // in order: a braced list
    static constexpr bool value = sizes[0] == 0;
};

/// Instantiates the steps and the tick of each behavior of List for
/// runtime RT, in order. A compiler instantiates a function that another
/// instantiation asks for one level deeper than it, even when it defers the
/// work: a parent's tick asking for its children's would nest once per
/// level of the graph. Asked for from the executive, children first, each
/// is one level below the executive's.
template <class RT, class List>
struct instance_code_instantiated;
template <class RT, class... B>
struct instance_code_instantiated<RT, type_list<B...>> {
    static constexpr std::array<bool, 1 + sizeof...(B)> each{true, behavior_instance<B>::template code_instantiated<RT>()...};
    static constexpr bool value = each[0];
};
}  // namespace detail

}  // namespace borg
