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
#include "walk_and_grab_workload.hpp"
#include "allocation_count.hpp"
#ifdef BORG_COUNT_ALLOCATIONS
#include "counting_allocator.hpp"  // the allocator itself, for all of borg-bench
#endif

#include <borg/executive.hpp>

// ------------------------------------------------------------ borg

namespace {

using borg_workload::percept_at;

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
            borg_workload::write_percept(m, percept_at(i), t);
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

using bench_user_code = borg_workload::baseline_user_code;  // the implementations' update, as borg's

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
            borg_workload::write_percept_same_semantics(g, percept_at(i), t);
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
            borg_workload::write_percept_bare(g, percept_at(i));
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
