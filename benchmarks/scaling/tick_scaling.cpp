// BM_tick_scaling_borg/N and BM_tick_scaling_handwritten/N: the tick of a
// tree of N running behaviors (benchmarks/scaling/make_scaling.py), borg's
// executive against the same graph written as plain C++. Compiled once per
// N with BORG_SCALING_N and BORG_SCALING_NAMESPACE set; each build of this
// file registers its two benchmarks.
#include <benchmark/benchmark.h>

#include <cstdint>
#include <string>

#include BORG_SCALING_HEADER  // borg-gen's header for the graph
#include BORG_SCALING_GRAPH   // the implementations and the hand-written graph
#include "allocation_count.hpp"  // the allocator itself is in tick_walk_and_grab.cpp

#include <borg/executive.hpp>

namespace {

namespace graph = BORG_SCALING_NAMESPACE;
using executive = borg::executive<graph::node_0>;

constexpr double dt = 0.01;  // seconds per tick; perception writes every 4 ticks

// One graph of each kind for every run of its benchmark (N = 1000 is a few
// hundred KiB: not on the stack), its clock going on across runs. At
// namespace scope, not a function's static: g++ laid the timed loop after a
// static's initialization guard out in the function's cold part.
executive scaling_exec;
graph::hand_graph scaling_hand;
struct clock_state {
    double t = 0;
    std::uint64_t i = 0;
};
clock_state borg_clock, hand_clock;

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
    if (running != graph::instance_count)
        state.SkipWithError(("the graph does not run all instances: " + std::to_string(running)).c_str());
    state.counters["allocs_per_tick"] = benchmark::Counter(static_cast<double>(allocs) / static_cast<double>(ticks ? ticks : 1));
    state.counters["instances"] = benchmark::Counter(running);
    exec.stop();
}

void BM_tick_scaling_handwritten(benchmark::State& state) {
    auto& g = scaling_hand;
    double& t = hand_clock.t;
    std::uint64_t& i = hand_clock.i;
    g = graph::hand_graph{};
    g.now = t;
    g.perceive(i, t);
    g.start_root();
    g.tick();
    for (auto _ : state) {
        t += dt;
        ++i;
        if (i % 4 == 0) g.perceive(i, t);
        g.now = t;
        g.tick();
        benchmark::DoNotOptimize(g);
    }
    const int running = g.running();
    if (running != graph::instance_count)
        state.SkipWithError(("the graph does not run all instances: " + std::to_string(running)).c_str());
    state.counters["instances"] = benchmark::Counter(running);
}

const auto registered = [] {
    const std::string n = std::to_string(graph::instance_count);
    benchmark::RegisterBenchmark(("BM_tick_scaling_borg/" + n).c_str(), BM_tick_scaling_borg);
    benchmark::RegisterBenchmark(("BM_tick_scaling_handwritten/" + n).c_str(), BM_tick_scaling_handwritten);
    return true;
}();

}  // namespace
