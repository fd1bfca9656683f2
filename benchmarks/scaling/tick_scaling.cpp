// BM_tick_scaling_borg/N, BM_tick_scaling_same_semantics/N and
// BM_tick_scaling_bare/N: the tick of a graph of N running behaviors
// (benchmarks/scaling/make_scaling.py), borg's executive against the same
// graph written as plain C++ twice (the same semantics, and the bare
// if-chain). Compiled once per N with BORG_SCALING_* set; each build of
// this file registers its three benchmarks.
#include <benchmark/benchmark.h>

#include <cstdint>
#include <string>

#include BORG_SCALING_HEADER  // borg-gen's header for the graph
#include BORG_SCALING_GRAPH   // the implementations and the hand-written graphs
#include "allocation_count.hpp"  // the allocator itself is in tick_walk_and_grab.cpp

#include <borg/executive.hpp>

namespace {

namespace graph = BORG_SCALING_NAMESPACE;
using executive = borg::executive<graph::node_0>;

constexpr double dt = 0.01;  // seconds per tick; perception writes every 4 ticks

// One graph of each kind for every run of its benchmark (N = 1000 is a few
// hundred KiB: not on the stack), its clock going on across runs, each
// started at the beginning of a run as borg's executive is. At namespace
// scope, not a function's static: g++ laid the timed loop after a static's
// initialization guard out in the function's cold part.
executive scaling_exec;
graph::same_semantics_graph scaling_same;
graph::bare_graph scaling_bare;
struct clock_state {
    double t = 0;
    std::uint64_t i = 0;
};
clock_state borg_clock, same_clock, bare_clock;

void check_running(benchmark::State& state, int running) {
    if (running != graph::instance_count)
        state.SkipWithError(("the graph does not run all instances: " + std::to_string(running)).c_str());
    state.counters["instances"] = benchmark::Counter(running);
}

void BM_tick_scaling_borg(benchmark::State& state) {
    auto& exec = scaling_exec;
    double& t = borg_clock.t;
    std::uint64_t& i = borg_clock.i;
    auto& m = exec.memory();
    graph::perceive(m, i, t);
    exec.start({});
    exec.tick(t);  // the first tick starts every child (all preconditions hold)
    const std::size_t allocs_before = borg_test::allocations();
    std::uint64_t ticks = 0;
    for (auto _ : state) {
        t += dt;
        ++i;
        if (i % 4 == 0) graph::perceive(m, i, t);
        exec.tick(t);
        ++ticks;
    }
    const std::size_t allocs = borg_test::allocations() - allocs_before;
    int running = 0;
    exec.for_each_instance([&](const borg::instance_info& info) { running += info.status == borg::status::running; });
    check_running(state, running);
    state.counters["allocs_per_tick"] = benchmark::Counter(static_cast<double>(allocs) / static_cast<double>(ticks ? ticks : 1));
    exec.stop();
}

void BM_tick_scaling_same_semantics(benchmark::State& state) {
    auto& g = scaling_same;
    double& t = same_clock.t;
    std::uint64_t& i = same_clock.i;
    g.perceive(i, t);
    g.start();
    g.tick(t);
    for (auto _ : state) {
        t += dt;
        ++i;
        if (i % 4 == 0) g.perceive(i, t);
        g.tick(t);
    }
    check_running(state, g.running());
    g.stop();
}

void BM_tick_scaling_bare(benchmark::State& state) {
    auto& g = scaling_bare;
    double& t = bare_clock.t;
    std::uint64_t& i = bare_clock.i;
    g.perceive(i);
    g.start();
    g.tick(t);
    for (auto _ : state) {
        t += dt;
        ++i;
        if (i % 4 == 0) g.perceive(i);
        g.tick(t);
    }
    check_running(state, g.running());
    g.stop();
}

const auto registered = [] {
    const std::string n = std::to_string(graph::instance_count);
    benchmark::RegisterBenchmark(("BM_tick_scaling_borg/" + n).c_str(), BM_tick_scaling_borg);
    benchmark::RegisterBenchmark(("BM_tick_scaling_same_semantics/" + n).c_str(), BM_tick_scaling_same_semantics);
    benchmark::RegisterBenchmark(("BM_tick_scaling_bare/" + n).c_str(), BM_tick_scaling_bare);
    return true;
}();

}  // namespace
