// A small simulated world for the behaviors of config/behaviors.config:
// implementations that act on memory the way perception would report it,
// so that walk_and_grab runs end to end without a robot.
#pragma once

#include "behaviors.hpp"

#include <borg/executive.hpp>

namespace scenario {

/// The world the implementations change and the test perceives.
struct world {
    robot::location at = robot::location::hallway;
    bool cup_on_table = true;
    bool holding = false;
    double distance_to_cup = 1.0;
};

}  // namespace scenario

struct robot::goto_location_direct {
    int steps = 0;
    void update(auto& ctx) {
        if (++steps >= 3) ctx.body().at = ctx.params().location;
    }
};
struct robot::goto_location_waypoints {
    int steps = 0;
    void update(auto& ctx) {
        if (++steps >= 5) ctx.body().at = ctx.params().location;
    }
};
struct robot::grab_object_1 {};
struct robot::approach_object_1 {
    void update(auto& ctx) {
        auto& w = ctx.body();
        w.distance_to_cup = w.distance_to_cup > 0.25 ? w.distance_to_cup - 0.25 : 0.0;
    }
};
struct robot::close_gripper_1 {
    void update(auto& ctx) {
        if (ctx.body().cup_on_table && ctx.body().distance_to_cup == 0.0) {
            ctx.body().holding = true;
            ctx.body().cup_on_table = false;
        }
    }
};
struct robot::walk_and_grab_1 {};
struct robot::follow_me_1 {};

namespace scenario {

using executive = borg::executive<robot::walk_and_grab, world>;

/// Writes what the robot perceives of `w` into memory at time t.
inline void perceive(executive::memory_type& m, const world& w, borg::seconds t) {
    m.write<robot::keys::locations>(w.at, t);
    m.write<robot::keys::cup_visible>(w.cup_on_table || w.holding, t);
    m.write<robot::keys::cup_holding>(w.holding, t);
    m.write<robot::keys::cup_distance>(w.distance_to_cup, t);
    m.write<robot::keys::emptytable>(false, t);
    m.write<robot::keys::robot_battery>(12.4, t);
    m.write<robot::keys::robot_stalled>(false, t);
}

/// Runs walk_and_grab once from a fresh world; returns the number of ticks
/// it took (or `limit` if it did not finish).
inline int run_once(executive& exec, world& w, borg::seconds& t, int limit) {
    w = world{};
    exec.start({});
    for (int i = 0; i < limit; ++i) {
        perceive(exec.memory(), w, t);
        exec.tick(t);
        t += 0.1;
        if (exec.status() != borg::status::running) return i + 1;
    }
    return limit;
}

}  // namespace scenario
