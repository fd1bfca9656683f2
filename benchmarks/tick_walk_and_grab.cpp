// borg-bench: the tick of the architecture's walk_and_grab graph, borg
// against the same graph written by hand twice (benchmarks/baselines/: the
// same semantics as fast as plain C++ gets it, and the bare if-chain), in
// steady state while running (grab_object's approach is under way; memory
// values change every few ticks), with borg's heap allocations per tick
// counted.
//
//   borg-bench [--benchmark_format=json] [--benchmark_filter=...]
#include <benchmark/benchmark.h>

#include <cstdint>

#include "behaviors.hpp"
#include "baselines/walk_and_grab.hpp"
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
// The two baselines of benchmarks/baselines/walk_and_grab.hpp, driven as
// borg's executive is above: one object at namespace scope for every run,
// its clock going on across runs, started at each run and stopped after
// it; perception writes the same values at the same ticks, through each
// baseline's own write functions; the implementations' update is the same
// code as borg's (approach_object_1, goto_location's).

/// The implementations' update, as borg's above.
struct bench_user_code {
    double commanded = 0;
    void approach_update(double elapsed) {
        commanded = elapsed * 0.1;
        benchmark::DoNotOptimize(commanded);
    }
    void goto_update(const borg_baselines::location& target) { benchmark::DoNotOptimize(target); }
};

borg_baselines::walk_and_grab_same_semantics<bench_user_code> same_semantics_graph;
double same_semantics_clock = 0;

/// borg's semantics exactly (tests/baselines checks it against the executive).
void BM_tick_walk_and_grab_same_semantics(benchmark::State& state) {
    auto& g = same_semantics_graph;
    double& t = same_semantics_clock;
    g.start();
    std::uint64_t i = 0;
    for (auto _ : state) {
        if (i % 4 == 0) {
            const percept p = percept_at(i);
            g.write_cup_visible(p.visible, t);
            g.write_cup_distance(p.distance, t);
            g.write_cup_holding(false, t);
            g.write_emptytable(false, t);
            g.write_robot_battery(p.battery, t);
            g.write_robot_stalled(p.stalled, t);
        }
        g.tick(t);
        t += 0.01;
        ++i;
    }
    if (g.status_of(borg_baselines::instance::walk_and_grab) != borg_baselines::status::running)
        state.SkipWithError("the graph stopped running");
    g.stop();
}
BENCHMARK(BM_tick_walk_and_grab_same_semantics);

borg_baselines::walk_and_grab_bare<bench_user_code> bare_graph;
double bare_clock = 0;

/// The first if-chain: raw values, no freshness, no time stamps.
void BM_tick_walk_and_grab_bare(benchmark::State& state) {
    auto& g = bare_graph;
    double& t = bare_clock;
    g.start();
    std::uint64_t i = 0;
    for (auto _ : state) {
        if (i % 4 == 0) {
            const percept p = percept_at(i);
            g.write_cup_visible(p.visible);
            g.write_cup_distance(p.distance);
            g.write_cup_holding(false);
            g.write_emptytable(false);
            g.write_robot_battery(p.battery);
            g.write_robot_stalled(p.stalled);
        }
        g.tick(t);
        t += 0.01;
        ++i;
    }
    if (g.status_of(borg_baselines::instance::walk_and_grab) != borg_baselines::status::running)
        state.SkipWithError("the graph stopped running");
    g.stop();
}
BENCHMARK(BM_tick_walk_and_grab_bare);

}  // namespace

BENCHMARK_MAIN();
