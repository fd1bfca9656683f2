// Instructions per tick of borg-bench's scaling loops, for callgrind
// (README.md here): the three timed loops of scaling/tick_scaling.cpp, the
// same code, K ticks each, one noinline function per loop; BORG_SCALING_*
// as for tick_scaling.cpp:
//
//   scaling_loops borg|same|bare K
//
// PERIOD: perception every PERIOD ticks (4, as in borg-bench).
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string_view>

#include BORG_SCALING_HEADER
#include BORG_SCALING_GRAPH

#include <borg/executive.hpp>

#ifndef PERIOD
#define PERIOD 4
#endif

namespace graph = BORG_SCALING_NAMESPACE;

borg::executive<graph::node_0> scaling_exec;
graph::same_semantics_graph scaling_same;
graph::bare_graph scaling_bare;
constexpr double dt = 0.01;
double borg_t = 0, same_t = 0, bare_t = 0;
std::uint64_t borg_i = 0, same_i = 0, bare_i = 0;

__attribute__((noinline)) void run_borg(std::uint64_t ticks) {
    auto& exec = scaling_exec;
    double& t = borg_t;
    std::uint64_t& i = borg_i;
    auto& m = exec.memory();
    graph::perceive(m, i, t);
    exec.start({});
    exec.tick(t);
    for (std::uint64_t k = 0; k < ticks; ++k) {
        t += dt;
        ++i;
        if (i % PERIOD == 0) graph::perceive(m, i, t);
        exec.tick(t);
    }
    int running = 0;
    exec.for_each_instance([&](const borg::instance_info& info) { running += info.status == borg::status::running; });
    if (running != graph::instance_count) std::puts("borg: not every instance runs");
    exec.stop();
}

__attribute__((noinline)) void run_same(std::uint64_t ticks) {
    auto& g = scaling_same;
    double& t = same_t;
    std::uint64_t& i = same_i;
    g.perceive(i, t);
    g.start();
    g.tick(t);
    for (std::uint64_t k = 0; k < ticks; ++k) {
        t += dt;
        ++i;
        if (i % PERIOD == 0) g.perceive(i, t);
        g.tick(t);
    }
    if (g.running() != graph::instance_count) std::puts("same: not every instance runs");
    g.stop();
}

__attribute__((noinline)) void run_bare(std::uint64_t ticks) {
    auto& g = scaling_bare;
    double& t = bare_t;
    std::uint64_t& i = bare_i;
    g.perceive(i);
    g.start();
    g.tick(t);
    for (std::uint64_t k = 0; k < ticks; ++k) {
        t += dt;
        ++i;
        if (i % PERIOD == 0) g.perceive(i);
        g.tick(t);
    }
    if (g.running() != graph::instance_count) std::puts("bare: not every instance runs");
    g.stop();
}

int main(int argc, char** argv) {
    const std::string_view which = argc > 1 ? argv[1] : "";
    const std::uint64_t ticks = argc > 2 ? std::strtoull(argv[2], nullptr, 10) : 0;
    if (which == "borg") run_borg(ticks);
    else if (which == "same") run_same(ticks);
    else if (which == "bare") run_bare(ticks);
    else {
        std::fprintf(stderr, "usage: scaling_loops borg|same|bare TICKS\n");
        return 2;
    }
}
