// borg-counts: the instructions the walk_and_grab graph of
// config/behaviors.config costs per tick, start, stop, and when its child
// grab starts and finishes, counted by valgrind's callgrind (deterministic,
// unlike a timer). Run one region per process:
//
//   valgrind --tool=callgrind --instr-atstart=no --collect-atstart=no
//            --callgrind-out-file=out borg-counts --region tick
//
// The program always runs the same scenarios in the same order, whatever
// the region; only the region asked for is collected (the client requests
// of <valgrind/callgrind.h> around each of its events, no-ops outside
// valgrind). It prints on stdout, as JSON, how many events and how many
// pairs of collection toggles the region had, so that check_counts.py can
// take off the toggles' own instructions (region `calibration`: an empty
// call between two toggles) and divide by the events. It checks as it goes
// that the graph does what each scenario expects and exits 1 otherwise.
//
// Regions (see benchmarks/counts/README.md for exactly what each counts):
//   calibration          an empty call between two toggles, 1000 times
//   tick                 the steady tick loop as borg-bench's, writes every 4th tick, 10000 ticks
//   tick_with_writes     one steady step that writes the six keys and ticks
//   tick_without_writes  one steady step that only ticks
//   start                exec.start({}) with the graph stopped, 1000 times
//   stop                 exec.stop() with walk_and_grab, grab and approach running, 1000 times
//   grab_start           the step in which grab (and approach) start
//   grab_finish          the step in which grab finishes
#include <valgrind/callgrind.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <string_view>

#include "behaviors.hpp"
#include "walk_and_grab_workload.hpp"

#include <borg/executive.hpp>

namespace {

using executive_type = borg::executive<robot::walk_and_grab>;

/// Each tick's step of time, seconds. Small enough that the 10000 steady
/// ticks stay inside approach's timeout (20 s) and grab's (30 s): no
/// timeout fires in a measured tick.
constexpr double dt = 0.001;

using borg_workload::percept;  // borg-bench's workload (benchmarks/walk_and_grab_workload.hpp)
using borg_workload::percept_at;

// ------------------------------------------------------------ regions

enum class region : int {
    none = -1,
    calibration,
    tick,
    tick_with_writes,
    tick_without_writes,
    start,
    stop,
    grab_start,
    grab_finish,
    count_
};
constexpr std::string_view region_names[] = {"calibration", "tick",  "tick_with_writes", "tick_without_writes",
                                             "start",       "stop",  "grab_start",       "grab_finish"};
static_assert(std::size(region_names) == static_cast<std::size_t>(region::count_));

region selected = region::none;
struct tally {
    std::uint64_t toggles = 0;  // pairs of toggles (collection on, off)
    std::uint64_t events = 0;
};
tally tallies[static_cast<int>(region::count_)];

/// Runs f; collected (between two toggles) when r is the selected region.
/// Every measured thing is a call of a noinline function without
/// arguments, so that the code between the toggles has the same shape as
/// calibration's (an empty call): the difference is f's own work.
template <class F>
void measured(region r, F f, std::uint64_t events = 1) {
    if (r == selected) {
        CALLGRIND_TOGGLE_COLLECT;
        f();
        CALLGRIND_TOGGLE_COLLECT;
        ++tallies[static_cast<int>(r)].toggles;
    } else {
        f();
    }
    tallies[static_cast<int>(r)].events += events;
}

[[noreturn]] void fail(const char* what) {
    std::fprintf(stderr, "borg-counts: %s\n", what);
    std::exit(1);
}

// ------------------------------------------------------------ the steps

// What the steps work on: the executive, the step's percept and whether it
// writes, the clock. Globals, so that every step runs the same code
// whichever executive it drives.
executive_type* exec = nullptr;
percept current{};
bool writes = false;
double now = 0;

/// One step: perception writes the six keys (when `writes`), then the tick.
[[gnu::noinline]] void step() {
    auto& m = exec->memory();
    if (writes) {
        borg_workload::write_percept(m, current, now);
    }
    exec->tick(now);
    now += dt;
}

[[gnu::noinline]] void nothing() { __asm__ volatile("" : : : "memory"); }
[[gnu::noinline]] void do_start() { exec->start({}); }
[[gnu::noinline]] void do_stop() { exec->stop(); }

std::uint64_t loop_i = 0;
constexpr std::uint64_t steady_loop_ticks = 10000;
/// borg-bench's loop: the percept of tick i written every 4th tick, the tick, the clock.
[[gnu::noinline]] void steady_loop() {
    auto& e = *exec;
    auto& m = e.memory();
    double t = now;
    std::uint64_t i = loop_i;
    for (std::uint64_t k = 0; k < steady_loop_ticks; ++k) {
        if (i % 4 == 0) {
            borg_workload::write_percept(m, percept_at(i), t);
        }
        e.tick(t);
        t += dt;
        ++i;
    }
    now = t;
    loop_i = i;
}

borg::status status_of(std::string_view path) {
    const auto info = exec->find(path);
    return info ? info->status : borg::status::idle;
}
void expect(std::string_view path, borg::status s, const char* what) {
    if (status_of(path) != s) fail(what);
}

// ------------------------------------------------------------ the scenarios

executive_type calibration_exec, cycle_exec, steady_exec, rehearsal_exec, measured_exec;

/// Perception's cadence in a scenario: writes at every 4th step from the
/// first write on (borg-bench's), with borg-bench's values.
void set_percept(std::uint64_t i) {
    writes = i % 4 == 0;
    current = percept_at(i);
}

/// start and stop: 1000 cycles on one executive of start, 8 steps (the
/// first writes, so grab and approach run), stop. 10 cycles first, not
/// counted: the first start of an executive is not the steady case.
void start_stop_cycles() {
    exec = &cycle_exec;
    for (int c = 0; c < 1010; ++c) {
        const bool counted = c >= 10;
        if (counted) measured(region::start, do_start);
        else do_start();
        for (std::uint64_t i = 0; i < 8; ++i) {
            set_percept(i);
            step();
        }
        if (c == 10 || c == 1009) {
            expect("walk_and_grab/grab/approach", borg::status::running,
                   "start/stop cycle: approach is not running before the stop");
        }
        if (counted) measured(region::stop, do_stop);
        else do_stop();
        if (c == 10 || c == 1009) expect("walk_and_grab", borg::status::stopped, "start/stop cycle: the stop left walk_and_grab running");
    }
}

/// The steady tick: start, the first write (grab and approach start), 400
/// steps to settle, then borg-bench's loop (10000 ticks), then 400 steps
/// each counted alone (100 with writes, 300 without).
void steady() {
    exec = &steady_exec;
    do_start();
    std::uint64_t i = 0;
    for (; i < 400; ++i) {
        set_percept(i);
        step();
    }
    expect("walk_and_grab/grab/approach", borg::status::running, "steady: approach is not running");
    loop_i = i;
    measured(region::tick, steady_loop, steady_loop_ticks);
    i = loop_i;
    for (std::uint64_t k = 0; k < 400; ++k, ++i) {
        set_percept(i);
        measured(writes ? region::tick_with_writes : region::tick_without_writes, step);
    }
    expect("walk_and_grab/grab/approach", borg::status::running, "steady: approach stopped running during the measured ticks");
    for (const char* path : {"walk_and_grab", "walk_and_grab/grab", "walk_and_grab/grab/approach"}) {
        const auto info = exec->find(path);
        if (!info || info->failed) fail("steady: an instance failed (a timeout?) during the measured ticks");
    }
    do_stop();
}

/// What happens to grab in the grab scenario, step by step.
struct grab_events {
    long start_step = -1, finish_step = -1;
    bool start_writes = false, finish_writes = false;
    bool walk_started_with_finish = false;
};

/// The grab scenario, on a fresh executive: 2 steps without perception
/// (grab's precondition m.isnow(cup.visible == true) does not hold), then
/// borg-bench's cadence from step 2 on; from step 42 the cup is at 0 m
/// (approach finishes, closegripper starts), from step 50 it is held
/// (closegripper finishes, then grab). Run once to learn at which steps
/// grab starts and finishes, then again on another fresh executive,
/// counting those two steps.
constexpr long scenario_steps = 70;
grab_events grab_scenario(executive_type& e, const grab_events* count_at) {
    exec = &e;
    now = 1.0;  // both runs on the same clock
    grab_events seen;
    do_start();
    for (long s = 0; s < scenario_steps; ++s) {
        if (s < 2) {
            writes = false;
        } else {
            set_percept(static_cast<std::uint64_t>(s - 2));
            if (s >= 42) current.distance = 0.0;
            if (s >= 50) current.holding = true;
        }
        const borg::status before = status_of("walk_and_grab/grab");
        const bool wrote = writes;
        if (count_at && s == count_at->start_step) measured(region::grab_start, step);
        else if (count_at && s == count_at->finish_step) measured(region::grab_finish, step);
        else step();
        const borg::status after = status_of("walk_and_grab/grab");
        if (before == borg::status::idle && after == borg::status::running && seen.start_step < 0) {
            seen.start_step = s;
            seen.start_writes = wrote;
        }
        if (before == borg::status::running && after == borg::status::finished && seen.finish_step < 0) {
            seen.finish_step = s;
            seen.finish_writes = wrote;
            seen.walk_started_with_finish = status_of("walk_and_grab/walk_to_kitchen") == borg::status::running;
        }
    }
    if (seen.start_step < 0) fail("grab scenario: grab never started");
    if (seen.finish_step < 0) fail("grab scenario: grab never finished");
    expect("walk_and_grab/walk_to_kitchen", borg::status::running, "grab scenario: walk_to_kitchen is not running at the end");
    do_stop();
    return seen;
}

}  // namespace

int main(int argc, char** argv) {
    if (argc != 1 && argc != 3) {
        std::fprintf(stderr, "usage: borg-counts [--region NAME]\n");
        return 2;
    }
    if (argc == 3) {
        if (std::string_view(argv[1]) != "--region") {
            std::fprintf(stderr, "borg-counts: unknown argument '%s' (usage: borg-counts [--region NAME])\n", argv[1]);
            return 2;
        }
        for (std::size_t r = 0; r < std::size(region_names); ++r)
            if (region_names[r] == argv[2]) selected = static_cast<region>(r);
        if (selected == region::none) {
            std::fprintf(stderr, "borg-counts: unknown region '%s'; the regions are:", argv[2]);
            for (auto n : region_names) std::fprintf(stderr, " %.*s", static_cast<int>(n.size()), n.data());
            std::fprintf(stderr, "\n");
            return 2;
        }
    }
    CALLGRIND_START_INSTRUMENTATION;

    exec = &calibration_exec;
    for (int k = 0; k < 1000; ++k) measured(region::calibration, nothing);

    start_stop_cycles();
    steady();

    const grab_events rehearsal = grab_scenario(rehearsal_exec, nullptr);
    const grab_events counted = grab_scenario(measured_exec, &rehearsal);
    if (counted.start_step != rehearsal.start_step || counted.finish_step != rehearsal.finish_step)
        fail("grab scenario: the counted run differs from the rehearsal");
    if (tallies[static_cast<int>(region::grab_start)].events != 1 || tallies[static_cast<int>(region::grab_finish)].events != 1)
        fail("grab scenario: grab's start and finish are not in different steps");

    std::printf("{\n  \"regions\": {\n");
    for (std::size_t r = 0; r < std::size(region_names); ++r) {
        std::printf("    \"%.*s\": {\"events\": %llu, \"toggles\": %llu}%s\n", static_cast<int>(region_names[r].size()),
                    region_names[r].data(), static_cast<unsigned long long>(tallies[r].events),
                    static_cast<unsigned long long>(tallies[r].toggles), r + 1 < std::size(region_names) ? "," : "");
    }
    std::printf("  },\n");
    std::printf("  \"grab\": {\"start_step\": %ld, \"start_writes\": %s, \"finish_step\": %ld, \"finish_writes\": %s, "
                "\"walk_to_kitchen_started_with_finish\": %s}\n}\n",
                counted.start_step, counted.start_writes ? "true" : "false", counted.finish_step,
                counted.finish_writes ? "true" : "false", counted.walk_started_with_finish ? "true" : "false");
    return 0;
}
