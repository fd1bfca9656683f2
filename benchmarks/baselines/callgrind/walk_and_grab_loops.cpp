// Instructions per tick of borg-bench's walk_and_grab loops, for callgrind
// (README.md here): the three timed loops of tick_walk_and_grab.cpp, the
// same code, K ticks each, one noinline function per loop:
//
//   walk_and_grab_loops borg|same|bare K
//
// PERIOD: perception every PERIOD ticks (4, as in borg-bench).
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string_view>

#include "baselines/walk_and_grab.hpp"
#include "behaviors.hpp"
#include "walk_and_grab_workload.hpp"

#include <borg/executive.hpp>

#ifndef PERIOD
#define PERIOD 4
#endif

namespace {
using borg_workload::percept_at;
using bench_user_code = borg_workload::baseline_user_code;  // the implementations' update, as borg's
}  // namespace

borg::executive<robot::walk_and_grab> walk_and_grab_exec;
borg_baselines::walk_and_grab_same_semantics<bench_user_code> same_semantics_graph;
borg_baselines::walk_and_grab_bare<bench_user_code> bare_graph;
double borg_clock = 0, same_clock = 0, bare_clock = 0;

__attribute__((noinline)) void run_borg(std::uint64_t ticks) {
    auto& exec = walk_and_grab_exec;
    double& t = borg_clock;
    auto& m = exec.memory();
    exec.start({});
    for (std::uint64_t i = 0; i < ticks; ++i) {
        if (i % PERIOD == 0) {
            borg_workload::write_percept(m, percept_at(i), t);
        }
        exec.tick(t);
        t += 0.01;
    }
    if (exec.status() != borg::status::running) std::puts("borg: the graph stopped running");
    exec.stop();
}

__attribute__((noinline)) void run_same(std::uint64_t ticks) {
    auto& g = same_semantics_graph;
    double& t = same_clock;
    g.start();
    for (std::uint64_t i = 0; i < ticks; ++i) {
        if (i % PERIOD == 0) {
            borg_workload::write_percept_same_semantics(g, percept_at(i), t);
        }
        g.tick(t);
        t += 0.01;
    }
    if (g.status_of(borg_baselines::instance::walk_and_grab) != borg_baselines::status::running)
        std::puts("same: the graph stopped running");
    g.stop();
}

__attribute__((noinline)) void run_bare(std::uint64_t ticks) {
    auto& g = bare_graph;
    double& t = bare_clock;
    g.start();
    for (std::uint64_t i = 0; i < ticks; ++i) {
        if (i % PERIOD == 0) {
            borg_workload::write_percept_bare(g, percept_at(i));
        }
        g.tick(t);
        t += 0.01;
    }
    if (g.status_of(borg_baselines::instance::walk_and_grab) != borg_baselines::status::running)
        std::puts("bare: the graph stopped running");
    g.stop();
}

int main(int argc, char** argv) {
    const std::string_view which = argc > 1 ? argv[1] : "";
    const std::uint64_t ticks = argc > 2 ? std::strtoull(argv[2], nullptr, 10) : 0;
    if (which == "borg") run_borg(ticks);
    else if (which == "same") run_same(ticks);
    else if (which == "bare") run_bare(ticks);
    else {
        std::fprintf(stderr, "usage: walk_and_grab_loops borg|same|bare TICKS\n");
        return 2;
    }
}
