// borg/detail/instance_core.hpp - what every behavior instance holds, whatever its
// behavior: status, flags, deadline, where its record is, and the
// bookkeeping of a start, a stop and a finish.
//
// behavior_instance<B> (borg/instance.hpp) derives from it and adds what
// depends on B: parameters and the running implementation. What a running
// tick does not read (name, number, start time, failure reasons) is the
// instance's record, apart (borg/detail/instance_record.hpp).
// Keeping the rest here means a graph of a thousand behaviors compiles it
// once, not a thousand times. That includes the rare paths themselves (a
// start, its retries, the end of a run, a failure): they are written here
// once per runtime type and reach what depends on B through B's table of
// steps (behavior_steps), so that per behavior only those steps are
// compiled. The optimizer's time on a large graph is mostly per-behavior
// code; the tick stays in behavior_instance<B>, without indirect calls.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <string_view>

#include "borg/attributes.hpp"
#include "borg/behavior_declaration.hpp"
#include "borg/expr/terminals.hpp"
#include "borg/select/outcome.hpp"
#include "borg/status.hpp"
#include "borg/time.hpp"
#include "borg/detail/instance_record.hpp"
#include "borg/detail/time_bound.hpp"
#include "borg/trace.hpp"

namespace borg::detail {

class instance_core;

/// The rare steps of a run that depend on behavior B, for the code that
/// instance_core shares among all behaviors (one table per behavior and
/// runtime type RT, filled in by behavior_instance<B>). Steps that no
/// implementation of B needs are null, and cost neither code nor a call.
template <class RT>
struct behavior_steps {
    std::size_t implementation_count;
    unsigned retry_next;
    seconds timeout;
    /// Clears the reasons, then builds the state of the implementation
    /// begin_attempt chose (none is alive), its children named and numbered.
    void (*emplace)(instance_core&, RT&);
    /// The running implementation's on_start(ctx) / on_stop(ctx); null
    /// when no implementation of B may have one.
    void (*on_start)(instance_core&, RT&);
    void (*on_stop)(instance_core&, RT&);
    /// Stops the running implementation's children; null when no
    /// implementation of B has children.
    void (*stop_children)(instance_core&, RT&, std::string_view why);
    /// Destroys the running implementation's state; null when every
    /// implementation state of B is trivially destructible.
    void (*reset)(instance_core&) noexcept;
    /// B's selector (see behavior_access), through code shared by all
    /// behaviors whose selectors have the same type.
    std::size_t (*choose)(void* selector, std::uint64_t excluded) noexcept;
    void (*record)(void* selector, std::size_t implementation, const select::outcome&) noexcept;
};

/// The implementations tried in the current start (bit i: implementation
/// i), kept only by the instances of behaviors that may retry (retry_next
/// with more than one implementation): for the others the first attempt
/// is the only one, and it excludes nothing.
struct retry_state {
    std::uint64_t tried = 0;
};

/// B's steps and B's selector: what the shared rare paths are given, and
/// the instance's retry_state (null when B does not retry).
template <class RT>
struct behavior_access {
    const behavior_steps<RT>* steps;
    void* selector;
    retry_state* retry = nullptr;
};

/// A selector of type S as the shared rare paths call it (behavior_steps'
/// choose and record): one pair of functions per selector type, whatever
/// the number of behaviors using it.
template <class S>
struct erased_selector {
    static std::size_t choose(void* s, std::uint64_t excluded) noexcept { return static_cast<S*>(s)->choose(excluded); }
    static void record(void* s, std::size_t i, const select::outcome& o) noexcept {
        static_cast<S*>(s)->record(i, o);
    }
};

class instance_core {
public:
    static constexpr std::size_t none = static_cast<std::size_t>(-1);

    /// Not yet bound to its record: its parent (or the executive) binds it
    /// before anything else asks it anything.
    constexpr instance_core() noexcept {}

    [[nodiscard]] constexpr borg::status status() const noexcept { return status_; }
    [[deprecated("the status is status()")]] [[nodiscard]] constexpr borg::status state() const noexcept {
        return status_;
    }
    [[nodiscard]] constexpr bool failed() const noexcept { return failed_; }
    [[nodiscard]] constexpr std::string_view name() const noexcept { return record_->name; }
    [[nodiscard]] constexpr std::string_view behavior_name() const noexcept { return record_->facts->behavior; }
    [[nodiscard]] constexpr std::uint32_t id() const noexcept { return record_->id; }
    [[nodiscard]] constexpr seconds started_at() const noexcept { return record_->started_at; }
    [[nodiscard]] constexpr bool stops_on_exception() const noexcept { return stop_on_exception_; }
    /// The index of the implementation chosen at the last start (none before).
    [[nodiscard]] constexpr std::size_t implementation_index() const noexcept {
        return implementation_ == no_implementation ? none : implementation_;
    }
    [[nodiscard]] constexpr std::string_view implementation_name() const noexcept {
        if (implementation_ == no_implementation) return {};
        return record_->facts->implementations[implementation_];
    }
    [[nodiscard]] constexpr expr::child_state child_state() const noexcept {
        return {status_ == status::running, status_ == status::finished, failed_};
    }

    constexpr void set_stop_on_exception(bool on) noexcept { stop_on_exception_ = on; }

protected:
    /// Its record is `r` (which outlives it, or is rebound first).
    constexpr void bind(instance_record& r) noexcept { record_ = &r; }
    constexpr void name_it(std::string_view name, bool stop_on_exception, std::uint32_t id) noexcept {
        record_->name = name;
        record_->id = id;
        stop_on_exception_ = stop_on_exception;
    }

    /// A new start: no implementation tried yet, `retries` retries allowed
    /// (at most 64 can happen: each tries an implementation not tried yet).
    constexpr void begin_start(unsigned retries, retry_state* r) noexcept {
        if (r != nullptr) r->tried = 0;
        retries_left_ = static_cast<std::uint8_t>(retries < 64 ? retries : 64);
    }
    /// Implementation `choice` runs from `now`; the flags of the last run are gone.
    constexpr void begin_attempt(std::size_t choice, seconds now, seconds timeout, retry_state* r) noexcept {
        implementation_ = static_cast<std::uint8_t>(choice);
        if (r != nullptr) r->tried |= std::uint64_t{1} << choice;
        status_ = status::running;
        failed_ = false;
        start_clock(now, timeout);
    }
    /// The run's clock starts at `at`: it times out once now - at > timeout.
    constexpr void start_clock(seconds at, seconds timeout) noexcept {
        record_->started_at = at;
        // now > deadline_ exactly when now - at > timeout (borg/detail/time_bound.hpp);
        // from -inf every time but -inf is later than the timeout
        deadline_ = timeout == no_timeout ? std::numeric_limits<double>::quiet_NaN()
                    : at == never         ? never
                                          : last_within(at, timeout);
    }
    /// Back to idle, flags cleared (the caller clears its reasons).
    constexpr void become_idle() noexcept {
        status_ = status::idle;
        failed_ = false;
    }
    /// True (once per attempt) when the run has taken longer than its timeout.
    [[nodiscard]] BORG_INLINE constexpr bool times_out(seconds now) noexcept {
        if (!(now > deadline_)) return false;
        deadline_ = std::numeric_limits<double>::quiet_NaN();  // the timeout reason is given once per attempt
        return true;
    }
    /// True when every one of `count` implementations was tried in this start.
    [[nodiscard]] static constexpr bool tried_all(const retry_state& r, std::size_t count) noexcept {
        const std::uint64_t all = count >= 64 ? ~std::uint64_t{0} : (std::uint64_t{1} << count) - 1;
        return (r.tried & all) == all;
    }

    template <class RT>
    BORG_COLD void report(RT& rt, trace_event::kind_t kind, std::string_view detail) const {
        rt.report(kind, *this, detail);
    }

    // ------------------------------------------------------------ the rare paths, shared
    // Templates on the runtime type only: compiled once per executive type,
    // whatever the number of behaviors.

    /// How a run ends: its postcondition held, it was stopped, or it failed
    /// and the next implementation replaces it (retry_next).
    enum class run_end : std::uint8_t { finished, stopped, retried };

    /// Chooses an implementation with B's selector and runs it.
    template <class RT>
    BORG_COLD void start_run(RT& rt, behavior_access<RT> b) {
        begin_start(b.steps->retry_next, b.retry);
        start_attempt(rt, b, {});
    }

    /// One attempt: an implementation not tried yet in this start.
    template <class RT>
    BORG_COLD void start_attempt(RT& rt, behavior_access<RT> b, std::string_view why) {
        const std::size_t choice = b.steps->choose(b.selector, b.retry != nullptr ? b.retry->tried : 0);
        if (choice >= b.steps->implementation_count) {
            report(rt, trace_event::selection_refused, "the selector chose no implementation");
            return;
        }
        // no state is alive here: every run frees its state as it ends (end_run)
        begin_attempt(choice, rt.now(), b.steps->timeout, b.retry);
        b.steps->emplace(*this, rt);
        alive_ = true;
        report(rt, trace_event::start, why);
        if (b.steps->on_start != nullptr) b.steps->on_start(*this, rt);
    }

    /// Stops this instance, its running children first. A stop with the
    /// failed flag teaches the selector a failure; one without teaches nothing.
    template <class RT>
    BORG_COLD void stop_run(RT& rt, behavior_access<RT> b, std::string_view why) {
        if (status_ != status::running) return;
        end_run(rt, b, run_end::stopped, why);
    }

    /// The end of a run: running children stopped, on_stop (unless the
    /// postcondition ended it), the selector told the outcome (a stop
    /// without the failed flag teaches nothing), the event reported, the
    /// implementation's storage freed.
    template <class RT>
    BORG_COLD void end_run(RT& rt, behavior_access<RT> b, run_end how, std::string_view why) {
        if (b.steps->stop_children != nullptr) {
            // string_views, not char pointers: no strlen at each end
            static constexpr std::string_view finished = "its parent finished", stopped = "its parent stopped",
                                              retried = "its parent tries another implementation";
            b.steps->stop_children(*this, rt, how == run_end::finished ? finished : how == run_end::stopped ? stopped : retried);
        }
        if (how != run_end::finished && b.steps->on_stop != nullptr) b.steps->on_stop(*this, rt);
        if (how == run_end::finished) status_ = status::finished;
        if (how == run_end::stopped) status_ = status::stopped;
        if (how != run_end::stopped || failed_)
            b.steps->record(b.selector, implementation_,
                            {how == run_end::finished && !failed_, rt.now() - record_->started_at});
        report(rt, how == run_end::finished ? trace_event::finish : trace_event::stop, why);
        free_state(b);
    }

    /// Destroys the implementation's state (nothing to run when it is
    /// trivially destructible: alive_ alone says the storage is free).
    template <class RT>
    void free_state(behavior_access<RT> b) noexcept {
        if (b.steps->reset != nullptr) b.steps->reset(*this);
        alive_ = false;
    }

    /// retry_next: after a failure, the next best implementation not tried
    /// in this start replaces the failed one. True if one did.
    template <class RT>
    BORG_COLD bool retry_run(RT& rt, behavior_access<RT> b) {
        if (b.retry == nullptr || retries_left_ == 0 || tried_all(*b.retry, b.steps->implementation_count)) return false;
        --retries_left_;
        end_run(rt, b, run_end::retried, "failed; trying the next implementation");
        start_attempt(rt, b, "retry after a failure");
        return status_ == status::running;
    }

    // Failures. The reasons are reached through the behavior's facts
    // (behavior_facts::reasons), so that these are compiled once per
    // runtime type: a function per behavior building its reasons' sink cost
    // g++ about a quarter of its time on a graph of a thousand behaviors.

    /// Sets the failed flag with a reason.
    template <class RT>
    BORG_COLD void fail(RT& rt, failure_reason::kind_t kind, std::string_view text) {
        const bool was_failed = failed_;
        failed_ = true;
        if (reasons_sink().add(failure_reason{kind, text, rt.now()}))
            report(rt, kind == failure_reason::exception ? trace_event::exception : trace_event::failure, text);
        else if (!was_failed)
            rt.note_change();  // the flag is new, the reason not (it did not fit)
    }
    /// Sets the failed flag with the reason of the behavior's table at
    /// `code` (0: the timeout; 1 + k: the k-th exception).
    template <class RT>
    BORG_COLD void fail(RT& rt, std::uint8_t code) {
        const bool was_failed = failed_;
        failed_ = true;
        if (reasons_sink().add(code, rt.now()))
            report(rt, code == 0 ? trace_event::failure : trace_event::exception, record_->facts->failure_table[code]);
        else if (!was_failed)
            rt.note_change();
    }
    [[nodiscard]] failure_sink reasons_sink() noexcept { return record_->facts->reasons(*record_); }

    static constexpr std::uint8_t no_implementation = 0xFF;

    // What every tick reads: 24 bytes on a 64-bit target (20 on a 32-bit
    // one), the smallest types, no padding but to align the deadline; what
    // only a retrying behavior needs is its instance's retry_state, and what
    // a steady tick does not read is the record.
    borg::status status_ = status::idle;
    bool failed_ = false;
    bool stop_on_exception_ = false;
    std::uint8_t implementation_ = no_implementation;
    std::uint8_t retries_left_ = 0;
    bool alive_ = false;  // the state of implementation_ is built (see borg/detail/implementation_storage.hpp)
    instance_record* record_ = nullptr;
    seconds deadline_ = std::numeric_limits<double>::quiet_NaN();  // NaN: no timeout to come
};

}  // namespace borg::detail
