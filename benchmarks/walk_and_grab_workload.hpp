// benchmarks/walk_and_grab_workload.hpp - the walk_and_grab workload that
// borg-bench, borg-counts and the callgrind loops (baselines/callgrind/)
// measure: implementations that keep the graph running (grab's approach
// never ends by itself), what perception reports at tick i, its six writes
// into borg's memory, and the same update code for the hand-written
// baselines. Include after the generated behaviors.hpp (namespace robot).
#pragma once

#include <cstdint>

namespace borg_workload {

/// Keeps a value alive for the optimizer without emitting code (what
/// Google Benchmark's DoNotOptimize does; borg-counts has no Google Benchmark).
template <class T>
inline void keep(const T& value) {
    __asm__ volatile("" : : "r,m"(value) : "memory");
}
template <class T>
inline void keep(T& value) {
    __asm__ volatile("" : "+r,m"(value) : : "memory");
}

}  // namespace borg_workload

struct robot::goto_location_direct {
    void update(auto& ctx) { borg_workload::keep(ctx.params().location); }
};
struct robot::goto_location_waypoints {
    void update(auto& ctx) { borg_workload::keep(ctx.params().location); }
};
struct robot::grab_object_1 {};
struct robot::approach_object_1 {
    double commanded = 0;
    void update(auto& ctx) {
        commanded = ctx.elapsed() * 0.1;
        borg_workload::keep(commanded);
    }
};
struct robot::close_gripper_1 {};
struct robot::walk_and_grab_1 {};
struct robot::follow_me_1 {};

namespace borg_workload {

/// What perception reports at tick i: the cup visible, 0.5 m away and
/// creeping closer, not held, the battery draining slowly; values change
/// every few ticks.
struct percept {
    bool visible;
    double distance;
    bool holding;
    double battery;
    bool stalled;
};
constexpr percept percept_at(std::uint64_t i) noexcept {
    return {true, 0.5 + static_cast<double>(i % 8) * 0.01, false, 12.6 - static_cast<double>(i % 1000) * 1e-4,
            (i % 97) == 0};
}

/// The six keys perception writes, into borg's memory at time t.
template <class Memory>
inline void write_percept(Memory& m, const percept& p, double t) {
    m.write(robot::mem::cup_visible, p.visible, t);
    m.write(robot::mem::cup_distance, p.distance, t);
    m.write(robot::mem::cup_holding, p.holding, t);
    m.write(robot::mem::emptytable, false, t);
    m.write(robot::mem::robot_battery, p.battery, t);
    m.write(robot::mem::robot_stalled, p.stalled, t);
}

/// The same six writes into a hand-written baseline
/// (benchmarks/baselines/walk_and_grab.hpp): the same-semantics graph keeps
/// the time of each write, the bare one does not.
template <class Graph>
inline void write_percept_same_semantics(Graph& g, const percept& p, double t) {
    g.write_cup_visible(p.visible, t);
    g.write_cup_distance(p.distance, t);
    g.write_cup_holding(p.holding, t);
    g.write_emptytable(false, t);
    g.write_robot_battery(p.battery, t);
    g.write_robot_stalled(p.stalled, t);
}
template <class Graph>
inline void write_percept_bare(Graph& g, const percept& p) {
    g.write_cup_visible(p.visible);
    g.write_cup_distance(p.distance);
    g.write_cup_holding(p.holding);
    g.write_emptytable(false);
    g.write_robot_battery(p.battery);
    g.write_robot_stalled(p.stalled);
}

/// The implementations' update above, as the hand-written baselines call it
/// (benchmarks/baselines/walk_and_grab.hpp's UserCode).
struct baseline_user_code {
    double commanded = 0;
    void approach_update(double elapsed) {
        commanded = elapsed * 0.1;
        keep(commanded);
    }
    template <class Location>
    void goto_update(const Location& target) {
        keep(target);
    }
};

}  // namespace borg_workload
