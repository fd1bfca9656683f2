// Instructions per tick of borg-bench's walk_and_grab loops, for callgrind
// (README.md here): the three timed loops of tick_walk_and_grab.cpp, the
// same code, K ticks each, one noinline function per loop:
//
//   walk_and_grab_loops borg|same|bare K
//
// PERIOD: perception every PERIOD ticks (4, as in borg-bench).
#include <benchmark/benchmark.h>  // DoNotOptimize, as in borg-bench's implementations

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string_view>

#include "baselines/walk_and_grab.hpp"
#include "behaviors.hpp"

#include <borg/executive.hpp>

#ifndef PERIOD
#define PERIOD 4
#endif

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

struct percept {
    bool visible;
    double distance;
    double battery;
    bool stalled;
};
constexpr percept percept_at(std::uint64_t i) noexcept {
    return {true, 0.5 + static_cast<double>(i % 8) * 0.01, 12.6 - static_cast<double>(i % 1000) * 1e-4, (i % 97) == 0};
}
struct bench_user_code {
    double commanded = 0;
    void approach_update(double elapsed) {
        commanded = elapsed * 0.1;
        benchmark::DoNotOptimize(commanded);
    }
    void goto_update(const borg_baselines::location& target) { benchmark::DoNotOptimize(target); }
};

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
