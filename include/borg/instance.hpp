// borg/instance.hpp - one behavior instance of the graph and its tick.
//
// An instance holds its status, failed flag and reasons, its parameters and
// the state of its running implementation: the user's implementation object
// and the instances of its children. The implementations of one behavior
// share storage (borg::one_of): only one runs at a time.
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

#include <boost/hana/at.hpp>
#include <boost/hana/unpack.hpp>
#include <boost/hana/length.hpp>

#include "borg/child_slots.hpp"
#include "borg/attributes.hpp"
#include "borg/expr/reads_parameter.hpp"
#include "borg/graph.hpp"
#include "borg/implementation_hooks.hpp"
#include "borg/one_of.hpp"
#include "borg/select/outcome.hpp"
#include "borg/status.hpp"
#include "borg/trace.hpp"

namespace borg {

template <class Behavior>
class behavior_instance;

template <class B, class I, class RT>
class implementation_context;

namespace detail {
template <class List>
struct instances_of;
template <class... C>
struct instances_of<type_list<C...>> {
    using type = child_slots<behavior_instance<C>...>;
};
}  // namespace detail

/// The running state of implementation I: the user's object and the
/// instances of its children.
template <class I>
struct implementation_state {
    using declaration = I;
    typename I::type implementation{};
    typename detail::instances_of<child_behaviors_t<I>>::type children{};
};

/// What a condition sees while it is evaluated for an instance of B running
/// implementation I: the memory, B's parameters, and I's children.
template <class Memory, class B, class I>
struct instance_environment {
    const Memory& memory;
    const typename B::params_type& parameters;
    const implementation_state<I>& state;

    template <class Key>
    [[nodiscard]] BORG_INLINE constexpr auto read() const noexcept {
        return memory.template read<Key>();
    }
    template <class Key>
    [[nodiscard]] BORG_INLINE constexpr bool fresh() const noexcept {
        return memory.template fresh<Key>();
    }
    template <class Q>
    [[nodiscard]] BORG_INLINE constexpr bool wasever(const Q& q) const noexcept {
        return memory.wasever(q);
    }
    [[nodiscard]] constexpr const typename B::params_type& params() const noexcept { return parameters; }

    /// True when `condition` holds. A condition that reads neither a
    /// parameter nor a child is evaluated on the memory alone, so that all
    /// behaviors with the same condition share its code.
    template <class Condition>
    [[nodiscard]] BORG_INLINE constexpr bool holds(const Condition& condition) const noexcept {
        using E = typename Condition::expression_type;
        if constexpr (!expr::reads_parameter_v<E> && !expr::reads_child_status_v<E>) return condition.holds(memory);
        else return condition.holds(*this);
    }

    template <fixed_string Name>
    [[nodiscard]] constexpr expr::child_state child() const noexcept {
        static_assert(implementation_has_child<B, I, Name>::value);
        if constexpr (child_index<I, Name>() != no_such_child) {
            return child_at<child_index<I, Name>()>(state.children).child_state();
        } else {
            return {};
        }
    }
};

template <class Behavior>
class behavior_instance {
public:
    using behavior = Behavior;
    using params_type = typename Behavior::params_type;
    using implementations = typename Behavior::implementations;
    static constexpr std::size_t implementation_count = implementations::size;
    static constexpr std::size_t exception_count =
        decltype(boost::hana::length(Behavior::exceptions))::value;
    /// The timeout, each exception, and up to four set_failed reasons.
    using reasons_type = failure_list<exception_count + 5>;
    static constexpr std::size_t none = static_cast<std::size_t>(-1);

    // ------------------------------------------------------------ what anyone may ask

    [[nodiscard]] constexpr borg::status state() const noexcept { return status_; }
    [[nodiscard]] constexpr bool failed() const noexcept { return failed_; }
    [[nodiscard]] constexpr const reasons_type& reasons() const noexcept { return reasons_; }
    [[nodiscard]] constexpr const params_type& params() const noexcept { return params_; }
    [[nodiscard]] constexpr std::string_view name() const noexcept { return name_; }
    [[nodiscard]] constexpr std::uint32_t id() const noexcept { return id_; }
    [[nodiscard]] constexpr seconds started_at() const noexcept { return started_at_; }
    [[nodiscard]] constexpr bool stops_on_exception() const noexcept { return stop_on_exception_; }
    /// The index of the implementation chosen at the last start (none before).
    [[nodiscard]] constexpr std::size_t implementation_index() const noexcept { return implementation_; }
    [[nodiscard]] constexpr std::string_view implementation_name() const noexcept {
        if (implementation_ == none) return {};
        return implementation_names()[implementation_];
    }
    [[nodiscard]] static constexpr std::array<std::string_view, implementation_count> implementation_names() noexcept {
        return []<class... I>(type_list<I...>) {
            return std::array<std::string_view, implementation_count>{I::name...};
        }(implementations{});
    }
    [[nodiscard]] constexpr expr::child_state child_state() const noexcept {
        return {status_ == status::running, status_ == status::finished, failed_};
    }

    // ------------------------------------------------------------ what the parent does

    constexpr void init(std::string_view name, const params_type& p, bool stop_on_exception,
                        std::uint32_t id) noexcept {
        name_ = name;
        params_ = p;
        stop_on_exception_ = stop_on_exception;
        id_ = id;
    }
    constexpr void set_params(const params_type& p) noexcept { params_ = p; }
    /// Moves the start time (the executive's first tick fixes the root's).
    constexpr void restart_clock(seconds at) noexcept { started_at_ = at; }
    constexpr void set_stop_on_exception(bool on) noexcept { stop_on_exception_ = on; }

    /// Chooses an implementation with B's selector and runs it.
    template <class RT>
    BORG_COLD void start(RT& rt) {
        tried_ = 0;
        retries_left_ = Behavior::retry_next;
        start_attempt(rt, {});
    }

    /// Stops this instance, its running children first. A stop with the
    /// failed flag teaches the selector a failure; one without teaches nothing.
    template <class RT>
    BORG_COLD void stop(RT& rt, std::string_view why) {
        if (status_ != status::running) return;
        stop_children(rt, "its parent stopped");
        call_on_stop(rt);
        status_ = status::stopped;
        if (failed_) rt.template selector<Behavior>().record(implementation_, {false, rt.now() - started_at_});
        rt.report(trace_event::stop, *this, why);
        state_.reset();
    }

    /// Back to idle, so that it starts again when its precondition holds.
    template <class RT>
    BORG_COLD void restart(RT& rt) {
        stop(rt, "restarted");
        status_ = status::idle;
        failed_ = false;
        timed_out_ = false;
        reasons_.clear();
    }

    /// Sets the failed flag with a reason.
    template <class RT>
    BORG_COLD void set_failed(RT& rt, failure_reason::kind_t kind, std::string_view text) {
        failed_ = true;
        if (reasons_.add({kind, text, rt.now()}))
            rt.report(kind == failure_reason::exception ? trace_event::exception : trace_event::failure, *this, text);
    }

    /// One tick of a running instance (see the top of this file).
    template <class RT>
    void tick(RT& rt) {
        if (status_ != status::running) return;
        if constexpr (implementation_count == 1)
            tick_running(rt, state_.template get<0>());  // running: the one implementation is alive
        else
            with_implementation([&](auto& st) { tick_running(rt, st); });
    }

    /// Calls f(instance, depth) for this instance and those below it.
    template <class F>
    void for_each(F& f, std::size_t depth) const {
        f(*this, depth);
        with_implementation([&](const auto& st) {
            st.children.apply([&](const auto&... child) { (child.for_each(f, depth + 1), ...); });
        });
    }

    /// The state of the running implementation, if it is I.
    template <class I>
    [[nodiscard]] implementation_state<I>* state_of() noexcept {
        return state_.template get_if<index_of_v<implementations, I>>();
    }

private:
    /// One attempt: an implementation not tried yet in this start.
    template <class RT>
    BORG_COLD void start_attempt(RT& rt, std::string_view why) {
        const std::size_t choice = rt.template selector<Behavior>().choose(tried_);
        if (choice >= implementation_count) {
            rt.report(trace_event::selection_refused, *this, "the selector chose no implementation");
            return;
        }
        implementation_ = choice;
        tried_ |= std::uint64_t{1} << choice;
        status_ = status::running;
        failed_ = false;
        timed_out_ = false;
        reasons_.clear();
        started_at_ = rt.now();
        emplace_implementation(rt, std::make_index_sequence<implementation_count>{});
        rt.report(trace_event::start, *this, why);
        if constexpr (any_implementation_may_have_on_start) {
            with_implementation([&](auto& st) {
                using I = typename std::remove_reference_t<decltype(st)>::declaration;
                if constexpr (may_have_on_start_v<typename I::type>) {
                    implementation_context<Behavior, I, RT> ctx{*this, st, rt};
                    if constexpr (requires { st.implementation.on_start(ctx); }) st.implementation.on_start(ctx);
                }
            });
        }
    }

    /// retry_next: after a failure, the next best implementation not tried
    /// in this start replaces the failed one. True if one did.
    template <class RT>
    BORG_COLD bool retry_after_failure(RT& rt) {
        if (retries_left_ == 0 || (tried_ | ~all_implementations) == ~std::uint64_t{0}) return false;
        --retries_left_;
        stop_children(rt, "its parent tries another implementation");
        call_on_stop(rt);
        rt.template selector<Behavior>().record(implementation_, {false, rt.now() - started_at_});
        rt.report(trace_event::stop, *this, "failed; trying the next implementation");
        state_.reset();
        start_attempt(rt, "retry after a failure");
        return status_ == status::running;
    }

    /// The running implementation's on_stop(ctx), if it has one.
    template <class RT>
    void call_on_stop(RT& rt) {
        if constexpr (any_implementation_may_have_on_stop) {
            with_implementation([&](auto& st) {
                using I = typename std::remove_reference_t<decltype(st)>::declaration;
                if constexpr (may_have_on_stop_v<typename I::type>) {
                    implementation_context<Behavior, I, RT> ctx{*this, st, rt};
                    if constexpr (requires { st.implementation.on_stop(ctx); }) st.implementation.on_stop(ctx);
                }
            });
        }
    }

    static constexpr bool any_implementation_may_have_on_start = []<class... I>(type_list<I...>) {
        return (may_have_on_start_v<typename I::type> || ...);
    }(implementations{});
    static constexpr bool any_implementation_may_have_on_stop = []<class... I>(type_list<I...>) {
        return (may_have_on_stop_v<typename I::type> || ...);
    }(implementations{});

    static constexpr std::uint64_t all_implementations =
        implementation_count >= 64 ? ~std::uint64_t{0} : (std::uint64_t{1} << implementation_count) - 1;

    template <class RT, class I>
    void tick_running(RT& rt, implementation_state<I>& st) {
        using memory_type = std::remove_cvref_t<decltype(rt.memory())>;
        const instance_environment<memory_type, Behavior, I> env{rt.memory(), params_, st};

        // 1. postcondition
        if (env.holds(Behavior::postcondition)) {
            finish(rt);
            return;
        }
        // 2. timeout
        if (!timed_out_ && rt.now() - started_at_ > Behavior::timeout) {
            timed_out_ = true;
            set_failed(rt, failure_reason::timeout, "timeout");
        }
        // 3. exceptions
        bool exception = false;
        if constexpr (exception_count != 0) {
            boost::hana::unpack(Behavior::exceptions, [&](const auto&... e) {
                ((env.holds(e) ? (exception = true, set_failed(rt, failure_reason::exception, e.text)) : void()), ...);
            });
        }
        if (exception && stop_on_exception_) {
            stop(rt, "exception");
            return;
        }
        if (failed_ && retries_left_ != 0 && retry_after_failure(rt)) return;  // the check inline: the retry is cold
        // 4. children, in declared order
        tick_children(rt, st, env, std::make_index_sequence<child_count_v<I>>{});
        // 5. update
        if constexpr (may_have_update_v<typename I::type>) {
            implementation_context<Behavior, I, RT> ctx{*this, st, rt};
            if constexpr (requires { st.implementation.update(ctx); }) st.implementation.update(ctx);
        }
    }

    template <class RT, class I, class Env, std::size_t... K>
    void tick_children(RT& rt, implementation_state<I>& st, const Env& env, std::index_sequence<K...>) {
        (tick_child<K>(rt, st, env), ...);
    }

    template <std::size_t K, class RT, class I, class Env>
    void tick_child(RT& rt, implementation_state<I>& st, const Env& env) {
        auto& child = child_at<K>(st.children);
        if (child.state() == status::idle) {
            if (!env.holds(boost::hana::at_c<K>(children_of<I>()).precondition)) return;
            child.start(rt);
        }
        child.tick(rt);
    }

    template <class RT>
    BORG_COLD void finish(RT& rt) {
        stop_children(rt, "its parent finished");
        status_ = status::finished;
        rt.template selector<Behavior>().record(implementation_, {!failed_, rt.now() - started_at_});
        rt.report(trace_event::finish, *this, {});
        state_.reset();
    }

    template <class RT>
    void stop_children(RT& rt, std::string_view why) {
        with_implementation([&](auto& st) {
            st.children.apply([&](auto&... child) { (child.stop(rt, why), ...); });
        });
    }

    template <class RT, std::size_t... K>
    void emplace_implementation(RT& rt, std::index_sequence<K...>) {
        (void)((implementation_ == K ? (emplace_one<K>(rt), true) : false) || ...);
    }

    template <std::size_t K, class RT>
    void emplace_one(RT& rt) {
        using I = type_at_t<implementations, K>;
        auto& st = state_.template emplace<K>();
        init_children<I>(rt, st, std::make_index_sequence<child_count_v<I>>{});
    }

    template <class I, class RT, std::size_t... C>
    void init_children(RT& rt, implementation_state<I>& st, std::index_sequence<C...>) {
        (child_at<C>(st.children)
             .init(boost::hana::at_c<C>(children_of<I>()).name, boost::hana::at_c<C>(children_of<I>()).params,
                   boost::hana::at_c<C>(children_of<I>()).stop_on_exception, rt.next_id()),
         ...);
    }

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
        const std::size_t active = self.state_.index();
        (void)((active == K + 1 ? (f(*self.state_.template get_if<K>()), true) : false) || ...);
    }

    template <class List>
    struct states_of;
    template <class... I>
    struct states_of<type_list<I...>> {
        using type = one_of<implementation_state<I>...>;
    };

    borg::status status_ = status::idle;
    bool failed_ = false;
    bool timed_out_ = false;  // the timeout reason is given (once per attempt)
    bool stop_on_exception_ = false;
    std::uint32_t id_ = 0;
    std::size_t implementation_ = none;
    std::uint64_t tried_ = 0;          // implementations tried in this start (bit i)
    unsigned retries_left_ = 0;
    seconds started_at_ = 0;
    std::string_view name_ = Behavior::name;
    params_type params_{};
    reasons_type reasons_{};
    typename states_of<implementations>::type state_{};
};

}  // namespace borg
