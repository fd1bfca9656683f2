// borg/executive.hpp - the scheduler: start(params), tick(now), stop().
//
//   borg::executive<robot::walk_and_grab> exec;
//   exec.start({});
//   for (;;) { perceive(exec.memory(), t); exec.tick(t); t += 0.1; }
//
// The whole instance tree, the memory and every selector live in this one
// object (sizeof is its size); nothing is allocated after construction, the
// tick makes no virtual call and throws nothing. Time comes from the caller:
// a `now` earlier than the last tick counts as no time passing and is
// reported to the observer (trace_event::time_regression).
//
// Quiet ticks. When the last tick started, finished, stopped and failed
// nothing, nothing was written to the memory since, no other event happened
// (a start or stop by the caller), no key fresh at the last tick has gone
// stale and no running instance's timeout has passed, every condition has
// the answer it had: the tick would change nothing again. In a graph whose
// implementations have no update(ctx) such a quiet tick is skipped
// (skips_quiet_ticks); in one with updates every tick runs whole, since an
// update runs at every tick and may change anything. A skipped tick counts
// in ticks() and moves the memory's clock like any; quiet_ticks() counts
// them, skip_quiet_ticks(false) turns skipping off.
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <span>
#include <string_view>
#include <type_traits>
#include <utility>

#include "borg/attributes.hpp"
#include "borg/context.hpp"
#include "borg/detail/executive_arguments.hpp"
#include "borg/graph.hpp"
#include "borg/instance.hpp"
#include "borg/memory.hpp"
#include "borg/select.hpp"
#include "borg/select/persistence.hpp"
#include "borg/trace.hpp"

namespace borg {

/// The body of a graph that drives no robot.
struct no_body {};

namespace detail {
/// What an executive that skips quiet ticks keeps to know one (see
/// executive::quiet()): the events so far; at the end of the last tick the
/// events, the memory's writes, its time if nothing happened in it (else
/// NaN), and the earliest deadline of the instances it ran; from them,
/// once per quiet spell, the time until which nothing can change (NaN: not
/// known yet). Counts
/// are compared for equality only: 32 bits wrap harmlessly.
struct quiet_marks {
    std::uint32_t events = 0;
    std::uint32_t events_then = 0;
    std::uint32_t writes_then = 0;
    std::uint64_t ticks = 0;
    seconds since = std::numeric_limits<double>::quiet_NaN();
    seconds deadline = std::numeric_limits<double>::infinity();
    seconds until = std::numeric_limits<double>::quiet_NaN();
};
/// ... and one that does not (a graph with updates): nothing.
struct no_quiet_marks {};

/// The record of the root behavior B, or nothing where B is not a
/// behavior (a build error already: no second one from here).
template <bool IsBehavior>
struct root_record {
    template <class B>
    using type = behavior_record<B>;
};
struct no_record {};
template <>
struct root_record<false> {
    template <class>
    using type = no_record;
};
}  // namespace detail

/// What the executive reports of one instance (see for_each_instance / find).
struct instance_info {
    std::string_view name;            // the child's name, or the root behavior's
    std::string_view behavior;
    std::string_view implementation;  // empty before the first start
    borg::status status = borg::status::idle;
    bool failed = false;
    std::size_t depth = 0;            // 0 for the root
    std::uint32_t id = 0;
    failure_view reasons;  // why the failed flag is set, in the order it happened
};

/// Runs the behavior graph below Root. Body is what implementations drive
/// (ctx.body()); Observer receives the trace events (no_observer: none).
template <class RootArgument, class BodyArgument = no_body, class ObserverArgument = no_observer>
class executive {
    // One build error per argument that is not what it should be, naming
    // it and saying what it is, or for a graph with a cycle
    // (borg/detail/executive_arguments.hpp); the executive is then built
    // with a placeholder root, so that nothing else fails.
    static_assert(detail::root_argument<RootArgument>::ok && detail::body_argument<BodyArgument>::ok &&
                  detail::observer_argument<ObserverArgument>::ok);
    using Root = detail::checked_root_t<RootArgument>;
    using Body = detail::checked_body_t<BodyArgument, no_body>;
    using Observer = detail::checked_observer_t<ObserverArgument>;

public:
    using root_behavior = Root;
    using memory_type = borg::memory<typename Root::memory_schema, watched_queries_t<Root>>;
    using behaviors = behaviors_in_graph_t<Root>;
    static_assert(detail::instance_types_completed<behaviors_below_first_t<Root>>::value);  // before root_ (see there)
    /// Whether quiet ticks (see the top of this file) are skipped: no
    /// implementation of the graph has update(ctx).
    static constexpr bool skips_quiet_ticks = !detail::some_behavior_may_update<behaviors>::value;

    /// An executive with a body of its own; `seed` seeds the selectors.
    explicit executive(std::uint64_t seed = 1) noexcept
        requires std::is_default_constructible_v<Body>
        : owned_body_{std::in_place}, body_(&*owned_body_), selectors_(seed) {
        bind_root();
        watch_all();
    }
    /// An executive driving `body`, reporting to `observer`.
    explicit executive(Body& body, Observer observer = {}, std::uint64_t seed = 1) noexcept
        : body_(&body), observer_(observer), selectors_(seed) {
        bind_root();
        watch_all();
    }
    executive(const executive&) = delete;
    executive& operator=(const executive&) = delete;

    // ------------------------------------------------------------ running

    /// Starts the root behavior (stopping a run in progress first). Its
    /// clock starts now, or at the first tick if there was none yet.
    BORG_ENTRY void start(const typename Root::params_type& params = {}, bool stop_root_on_exception = false) {
        static_assert(code_instantiated);
        root_.restart(*this);
        root_.init(Root::name, params, stop_root_on_exception, next_id());
        root_.start(*this);
        started_before_first_tick_ = !ticked_;
    }

    /// One tick at time `now` (seconds on the caller's clock).
    void tick(seconds now) {
        if (!ticked_ && std::isnan(now)) {  // no time is known yet: nothing can run
            ++time_regressions_;
            report_executive(trace_event::time_regression, "tick(NaN) before any valid time: the tick is skipped");
            return;
        }
        if (!ticked_) {
            memory_.set_now(now);
            ticked_ = true;
            if (started_before_first_tick_) {
                root_.restart_clock(now);
                started_before_first_tick_ = false;
            }
        } else if (!(now >= memory_.now())) {
            ++time_regressions_;
            report_executive(trace_event::time_regression, "tick(now) earlier than the last tick, or NaN: no time passes");
        } else {
            memory_.set_now(now);
        }
        ++ticks_;
        static_assert(code_instantiated);
        if (root_.status() != status::running) return;
        if constexpr (skips_quiet_ticks) {
            if (quiet()) {
                ++quiet_.ticks;
                return;
            }
            const std::uint32_t events = quiet_.events, writes = memory_.writes();
            quiet_.deadline = std::numeric_limits<double>::infinity();  // the running instances' earliest, from this tick
            root_.tick(*this);
            // quiet from now if nothing happened in it (hooks may write, but only as something starts or stops)
            quiet_.since = quiet_.events == events && memory_.writes() == writes ? memory_.now()
                                                                                 : std::numeric_limits<double>::quiet_NaN();
            quiet_.events_then = quiet_.events;
            quiet_.writes_then = memory_.writes();
            quiet_.until = std::numeric_limits<double>::quiet_NaN();
        } else {
            root_.tick(*this);
        }
    }

    /// Stops the root behavior and everything below it.
    BORG_ENTRY void stop() {
        static_assert(code_instantiated);
        root_.stop(*this, "stopped by the executive");
    }

    // ------------------------------------------------------------ state

    [[nodiscard]] constexpr borg::status status() const noexcept { return root_.status(); }
    [[nodiscard]] constexpr bool failed() const noexcept { return root_.failed(); }
    [[nodiscard]] constexpr failure_view reasons() const noexcept { return root_.reasons(); }
    [[nodiscard]] constexpr const behavior_instance<Root>& root() const noexcept { return root_; }
    [[nodiscard]] constexpr std::uint64_t ticks() const noexcept { return ticks_; }
    [[nodiscard]] constexpr std::uint64_t time_regressions() const noexcept { return time_regressions_; }
    /// The ticks skipped so far because nothing could change in them (see the top of this file).
    [[nodiscard]] constexpr std::uint64_t quiet_ticks() const noexcept {
        if constexpr (skips_quiet_ticks) return quiet_.ticks;
        else return 0;
    }
    /// Whether quiet ticks are skipped (by default, where the graph allows:
    /// skips_quiet_ticks); off, every tick evaluates every running instance.
    constexpr void skip_quiet_ticks(bool on) noexcept { skip_enabled_ = on; }
    [[nodiscard]] constexpr bool skipping_quiet_ticks() const noexcept { return skips_quiet_ticks && skip_enabled_; }

    /// Calls f(instance_info) for each live instance, parents before children.
    template <class F>
    void for_each_instance(F&& f) const {
        auto visit = [&](const auto& instance, std::size_t depth) { f(info_of(instance, depth)); };
        root_.for_each(visit, 0);
    }

    /// The instance at `path`, child names separated by '/', starting with the
    /// root behavior's name: "walk_and_grab/grab/closegripper".
    [[nodiscard]] std::optional<instance_info> find(std::string_view path) const {
        std::array<std::string_view, 64> names{};
        std::optional<instance_info> found;
        for_each_instance([&](const instance_info& i) {
            if (found || i.depth >= names.size()) return;
            names[i.depth] = i.name;
            std::string_view rest = path;
            for (std::size_t d = 0; d <= i.depth; ++d) {
                const std::size_t slash = rest.find('/');
                const std::string_view part = rest.substr(0, slash);
                if (part != names[d]) return;
                if (d == i.depth) {
                    if (slash == std::string_view::npos) found = i;
                    return;
                }
                if (slash == std::string_view::npos) return;
                rest.remove_prefix(slash + 1);
            }
        });
        return found;
    }

    // ------------------------------------------------------------ what implementations and the caller use

    [[nodiscard]] constexpr memory_type& memory() noexcept { return memory_; }
    [[nodiscard]] constexpr const memory_type& memory() const noexcept { return memory_; }
    [[nodiscard]] constexpr Body& body() noexcept { return *body_; }
    /// The observer, e.g. a trace_recorder to read the events from.
    [[nodiscard]] constexpr Observer& observer() noexcept { return observer_; }
    [[nodiscard]] constexpr const Observer& observer() const noexcept { return observer_; }
    /// The time of the last tick. It is kept in one place, the memory's
    /// clock (memory().now(), what m.isnow compares stamps with), so that
    /// the tick reads one `now` for timeouts and freshness alike.
    [[nodiscard]] constexpr seconds now() const noexcept { return memory_.now(); }

    /// The selector of behavior B (shared by all its instances).
    template <class B>
    [[nodiscard]] constexpr auto& selector() noexcept {
        return static_cast<selector_slot<B>&>(selectors_).selector;
    }
    template <class B>
    [[nodiscard]] constexpr const auto& selector() const noexcept {
        return static_cast<const selector_slot<B>&>(selectors_).selector;
    }
    /// The same, named by an object of B's declaration: `exec.selector(robot::goto_location{})`
    /// (no `.template` where the executive's type depends on a template parameter).
    template <class B>
    [[nodiscard]] constexpr auto& selector(const B&) noexcept {
        static_assert(detail::list_contains<behaviors, B>::value, "borg executive: the behavior is not part of this executive's graph");
        if constexpr (detail::list_contains<behaviors, B>::value) return selector<B>();
        else return selector<Root>();  // not reached: the build fails above, with that one error
    }
    template <class B>
    [[nodiscard]] constexpr const auto& selector(const B&) const noexcept {
        static_assert(detail::list_contains<behaviors, B>::value, "borg executive: the behavior is not part of this executive's graph");
        if constexpr (detail::list_contains<behaviors, B>::value) return selector<B>();
        else return selector<Root>();  // not reached: the build fails above, with that one error
    }

    /// Calls f(behavior_name, implementation_names, selector) for each behavior of the graph.
    template <class F>
    void for_each_selector(F&& f) {
        detail::for_each_type(behaviors{}, [&]<class B>(std::type_identity<B>) {
            f(B::name, behavior_instance<B>::implementation_names(), selector<B>());
        });
    }
    template <class F>
    void for_each_selector(F&& f) const {
        detail::for_each_type(behaviors{}, [&]<class B>(std::type_identity<B>) {
            f(B::name, behavior_instance<B>::implementation_names(), selector<B>());
        });
    }

    /// Saves every selector's stats through `storage` (see borg/select/persistence.hpp;
    /// borg::save(exec, path) in borg/select/file_storage.hpp writes a file).
    template <select::stats_writer Storage>
    bool save_stats(Storage& storage) const noexcept {
        return select::save_stats(*this, storage);
    }
    /// Loads stats through `storage`, merged by behavior and implementation name.
    template <select::stats_reader Storage>
    select::load_report load_stats(Storage& storage, std::string_view where = "stats") noexcept {
        return select::load_stats(*this, storage, where);
    }

private:
    // What only the instances call: the rare paths report through
    // instance_core, a parent numbers its children as it builds them.
    friend class detail::instance_core;
    template <class>
    friend class borg::behavior_instance;
    template <class, class>
    friend class borg::child_handle;
    template <class, class, class>
    friend class borg::implementation_context;

    /// Tells the observer what happened to `instance`.
    constexpr void report(trace_event::kind_t kind, const detail::instance_core& instance, std::string_view detail) noexcept {
        if constexpr (skips_quiet_ticks) ++quiet_.events;  // something changed: the next tick is not quiet
        if constexpr (trace_observer<Observer>) {
            observer_.on_event({kind, memory_.now(), instance.id(), instance.name(), instance.behavior_name(),
                                instance.implementation_name(), detail});
        }
    }
    [[nodiscard]] constexpr std::uint32_t next_id() noexcept { return next_id_++; }

    /// A change that no event reports (a failed flag set without a new reason).
    constexpr void note_change() noexcept {
        if constexpr (skips_quiet_ticks) ++quiet_.events;
    }
    /// A running instance's deadline, in a tick (NaN: none; see quiet()).
    BORG_INLINE constexpr void note_deadline(seconds deadline) noexcept {
        if (deadline < quiet_.deadline) quiet_.deadline = deadline;
    }

    /// Whether this tick would do nothing: the last tick was quiet (no
    /// event in it), nothing happened since (no event, no write), and the
    /// clock has not passed the time when a key fresh at that tick goes
    /// stale or a running instance times out.
    [[nodiscard]] constexpr bool quiet() noexcept {
        if (!skip_enabled_ || !(quiet_.since == quiet_.since) || quiet_.events != quiet_.events_then ||
            memory_.writes() != quiet_.writes_then)
            return false;
        if (!(quiet_.until == quiet_.until)) {  // once per quiet spell: the keys fresh at its start
            const seconds fresh = memory_.fresh_until(quiet_.since);
            quiet_.until = fresh < quiet_.deadline ? fresh : quiet_.deadline;
        }
        return memory_.now() <= quiet_.until;
    }

    constexpr void report_executive(trace_event::kind_t kind, std::string_view detail) noexcept {
        if constexpr (trace_observer<Observer>) observer_.on_event({kind, memory_.now(), 0, "executive", Root::name, {}, detail});
    }

    template <class B>
    static instance_info info_of(const behavior_instance<B>& i, std::size_t depth) noexcept {
        return {i.name(), B::name, i.implementation_name(), i.status(), i.failed(), depth, i.id(), i.reasons()};
    }

    /// The root's record is the executive's (the others are built with their instances).
    void bind_root() noexcept {
        if constexpr (behavior_declaration<Root>) root_.bind(root_record_);  // (else a build error already)
    }

    /// Gives every m.wasever query of the graph its latch.
    void watch_all() noexcept {
        detail::for_each_type(behaviors{}, [&]<class B>(std::type_identity<B>) { watch_behavior<B>(); });
    }
    template <class B>
    void watch_behavior() noexcept {
        if constexpr (detail::behavior_wasever<B>::type::size != 0) {  // else nothing to watch, and no code
            auto watch = [&](const auto& q) { memory_.watch(q); };
            expr::for_each_wasever(B::postcondition.expression, watch);
            B::exceptions.apply([&](const auto&... e) { detail::in_order{(expr::for_each_wasever(e.expression, watch), 0)...}; });
            [&]<class... I>(type_list<I...>) {
                (children_of<I>().apply([&](const auto&... c) {
                     detail::in_order{(expr::for_each_wasever(c.precondition.expression, watch), 0)...};
                 }),
                 ...);
            }(typename B::implementations{});
        }
    }

    /// The instances' steps and ticks, instantiated children first, before
    /// the root's (see detail::instance_code_instantiated): what start, tick
    /// and stop assert first.
    static constexpr bool code_instantiated = detail::instance_code_instantiated<executive, behaviors_below_first_t<Root>>::value;

    std::optional<Body> owned_body_;
    Body* body_;
    Observer observer_{};
    memory_type memory_{};
    selector_slots<behaviors> selectors_;
    behavior_instance<Root> root_{};
    // The records of the instances (names, numbers, start times, reasons),
    // apart from the instances, which a tick walks (borg/detail/instance_record.hpp).
    typename detail::root_record<behavior_declaration<Root>>::template type<Root> root_record_{};
    bool ticked_ = false;
    bool started_before_first_tick_ = false;
    std::uint32_t next_id_ = 1;
    std::uint64_t ticks_ = 0;
    std::uint64_t time_regressions_ = 0;
    // Quiet ticks (see quiet()), kept only by a graph that skips them.
    [[no_unique_address]] std::conditional_t<skips_quiet_ticks, detail::quiet_marks, detail::no_quiet_marks> quiet_{};
    bool skip_enabled_ = true;
};

}  // namespace borg
