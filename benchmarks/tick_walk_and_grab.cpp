// borg-bench: the tick of the architecture's walk_and_grab graph, borg
// against the same logic written by hand, in steady state while running
// (grab_object's approach is under way; memory values change every few
// ticks), with the heap allocations per tick counted.
//
//   borg-bench [--benchmark_format=json] [--benchmark_filter=...]
#include <benchmark/benchmark.h>

#include <cstdint>
#include <limits>

#include "behaviors.hpp"
#include "allocation_count.hpp"
#ifdef BORG_COUNT_ALLOCATIONS
#include "counting_allocator.hpp"  // the allocator itself, for all of borg-bench
#endif

#include <borg/executive.hpp>

// ------------------------------------------------------------ borg

// Implementations that keep the graph running: the approach never ends.
struct robot::goto_location_direct {
    void update(auto& ctx) { benchmark::DoNotOptimize(ctx.params().location); }
};
struct robot::goto_location_waypoints {
    void update(auto& ctx) { benchmark::DoNotOptimize(ctx.params().location); }
};
struct robot::grab_object_1 {};
struct robot::approach_object_1 {
    double commanded = 0;
    void update(auto& ctx) {
        commanded = ctx.elapsed() * 0.1;
        benchmark::DoNotOptimize(commanded);
    }
};
struct robot::close_gripper_1 {};
struct robot::walk_and_grab_1 {};
struct robot::follow_me_1 {};

namespace {

/// What perception reports at tick i: the cup visible, 0.5 m away and
/// creeping closer, the battery draining slowly; values change every few ticks.
struct percept {
    bool visible;
    double distance;
    double battery;
    bool stalled;
};
constexpr percept percept_at(std::uint64_t i) noexcept {
    return {true, 0.5 + static_cast<double>(i % 8) * 0.01, 12.6 - static_cast<double>(i % 1000) * 1e-4, (i % 97) == 0};
}

// One executive for every run of the benchmark, its clock going on across
// runs as a robot's would. At namespace scope, not a function's static: g++
// laid the timed loop after a static's initialization guard out in the
// function's cold part (unaligned, optimized for size), and the measured
// time then depended on where that part landed in the binary.
borg::executive<robot::walk_and_grab> walk_and_grab_exec;
double walk_and_grab_clock = 0;

void BM_tick_walk_and_grab_borg(benchmark::State& state) {
    auto& exec = walk_and_grab_exec;
    double& t = walk_and_grab_clock;
    auto& m = exec.memory();
    exec.start({});
    std::uint64_t i = 0;
    const std::size_t allocs_before = borg_test::allocations();
    for (auto _ : state) {
        if (i % 4 == 0) {  // perception writes every 4 ticks (40 ms at 10 Hz would be every tick; this is harsher on latches)
            const percept p = percept_at(i);
            m.write(robot::mem::cup_visible, p.visible, t);
            m.write(robot::mem::cup_distance, p.distance, t);
            m.write(robot::mem::cup_holding, false, t);
            m.write(robot::mem::emptytable, false, t);
            m.write(robot::mem::robot_battery, p.battery, t);
            m.write(robot::mem::robot_stalled, p.stalled, t);
        }
        exec.tick(t);
        t += 0.01;
        ++i;
    }
    if (exec.status() != borg::status::running) state.SkipWithError("the graph stopped running");
    state.counters["allocs_per_tick"] = benchmark::Counter(
        static_cast<double>(borg_test::allocations() - allocs_before) / static_cast<double>(i ? i : 1));
    exec.stop();
}
BENCHMARK(BM_tick_walk_and_grab_borg);

// ------------------------------------------------------------ by hand

/// The same graph written by hand: structs, bools and if chains; freshness
/// and the never-written rule kept, so that both do the same work.
struct fact_b {
    bool value = false;
    double at = -std::numeric_limits<double>::infinity();
    bool written = false;
};
struct fact_d {
    double value = 0;
    double at = -std::numeric_limits<double>::infinity();
    bool written = false;
};
struct hand_memory {
    fact_b cup_visible, cup_holding, emptytable, stalled;
    fact_d cup_distance, battery;
    bool holding_was_true = false;  // m.wasever(cup.holding == true)
    double now = 0;
    static bool fresh(double at, double now, double f) { return now - at <= f; }
};

enum class st : std::uint8_t { idle, running, finished, stopped };

struct hand_graph {
    // walk_and_grab and its children grab (approach, closegripper) and walk_to_kitchen.
    st root = st::idle, grab = st::idle, approach = st::idle, closegripper = st::idle, walk = st::idle;
    bool root_failed = false, grab_failed = false, approach_failed = false, close_failed = false, walk_failed = false;
    double root_t = 0, grab_t = 0, approach_t = 0, close_t = 0, walk_t = 0;
    double commanded = 0;

    void tick(const hand_memory& m) {
        const double now = m.now;
        if (root != st::running) return;
        // walk_and_grab: postcondition walk_to_kitchen.finished() and m.wasever(cup.holding == true)
        if (walk == st::finished && m.holding_was_true) {
            root = st::finished;
            return;
        }
        // exception m.isnow(robot.battery < 11.0)
        if (m.battery.written && hand_memory::fresh(m.battery.at, now, 5.0) && m.battery.value < 11.0) root_failed = true;
        // child grab: precondition m.isnow(cup.visible == true)
        if (grab == st::idle && m.cup_visible.written && hand_memory::fresh(m.cup_visible.at, now, 0.5) &&
            m.cup_visible.value) {
            grab = st::running;
            grab_t = now;
        }
        if (grab == st::running) tick_grab(m);
        // child walk_to_kitchen: precondition grab.is_finished()
        if (walk == st::idle && grab == st::finished) {
            walk = st::running;
            walk_t = now;
        }
        if (walk == st::running) {
            // goto_location: postcondition m.isnow(locations == self.location) (never written here)
            if (now - walk_t > 60.0) walk_failed = true;
            if (m.stalled.written && hand_memory::fresh(m.stalled.at, now, 0.3) && m.stalled.value) walk_failed = true;
        }
    }

    void tick_grab(const hand_memory& m) {
        const double now = m.now;
        // postcondition closegripper.finished()
        if (closegripper == st::finished) {
            grab = st::finished;
            if (approach == st::running) approach = st::stopped;
            return;
        }
        if (now - grab_t > 30.0) grab_failed = true;
        // exception m.isnow(emptytable == true), stop_on_exception
        if (m.emptytable.written && hand_memory::fresh(m.emptytable.at, now, 5.0) && m.emptytable.value) {
            grab_failed = true;
            approach = approach == st::running ? st::stopped : approach;
            grab = st::stopped;
            return;
        }
        // child approach: precondition m.isnow(cup.visible == true)
        if (approach == st::idle && m.cup_visible.written && hand_memory::fresh(m.cup_visible.at, now, 0.5) &&
            m.cup_visible.value) {
            approach = st::running;
            approach_t = now;
        }
        if (approach == st::running) {
            // postcondition m.isnow(cup.distance <= 0.05); exception m.isnow(cup.visible == false); timeout 20
            if (m.cup_distance.written && hand_memory::fresh(m.cup_distance.at, now, 0.5) &&
                m.cup_distance.value <= 0.05) {
                approach = st::finished;
            } else {
                if (now - approach_t > 20.0) approach_failed = true;
                if (m.cup_visible.written && hand_memory::fresh(m.cup_visible.at, now, 0.5) && !m.cup_visible.value)
                    approach_failed = true;
                commanded = (now - approach_t) * 0.1;
                benchmark::DoNotOptimize(commanded);
            }
        }
        // child closegripper: precondition approach.finished()
        if (closegripper == st::idle && approach == st::finished) {
            closegripper = st::running;
            close_t = now;
        }
        if (closegripper == st::running && m.cup_holding.written && hand_memory::fresh(m.cup_holding.at, now, 5.0) &&
            m.cup_holding.value)
            closegripper = st::finished;
    }
};

void BM_tick_walk_and_grab_handwritten(benchmark::State& state) {
    hand_memory m;
    hand_graph g;
    g.root = st::running;
    std::uint64_t i = 0;
    double t = 0;
    const std::size_t allocs_before = borg_test::allocations();
    for (auto _ : state) {
        if (i % 4 == 0) {
            const percept p = percept_at(i);
            m.cup_visible = {p.visible, t, true};
            m.cup_distance = {p.distance, t, true};
            m.cup_holding = {false, t, true};
            m.emptytable = {false, t, true};
            m.battery = {p.battery, t, true};
            m.stalled = {p.stalled, t, true};
        }
        m.now = t;
        g.tick(m);
        benchmark::DoNotOptimize(g);
        t += 0.01;
        ++i;
    }
    if (g.root != st::running) state.SkipWithError("the graph stopped running");
    state.counters["allocs_per_tick"] = benchmark::Counter(
        static_cast<double>(borg_test::allocations() - allocs_before) / static_cast<double>(i ? i : 1));
}
BENCHMARK(BM_tick_walk_and_grab_handwritten);

}  // namespace

BENCHMARK_MAIN();
