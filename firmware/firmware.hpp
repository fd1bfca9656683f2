// The firmware's robot: what the implementations of config/behaviors.config
// drive (the body: actuator commands that main writes to the motor and
// gripper registers), the implementations, and the executive type.
#pragma once

#include <cstddef>

#include "behaviors.hpp"

#include <borg/executive.hpp>

namespace firmware {

/// The actuator commands of one tick.
struct body {
    float forward_speed = 0.0f;  // m/s
    float turn_rate = 0.0f;      // rad/s
    robot::location drive_target = robot::location::hallway;
    bool gripper_closed = false;
};

}  // namespace firmware

// ---------------------------------------------------------------- the implementations

/// Drives straight at the target.
struct robot::goto_location_direct {
    void update(auto& ctx) {
        auto& b = ctx.body();
        b.drive_target = ctx.params().location;
        b.forward_speed = 0.5f;
        b.turn_rate = 0.0f;
    }
    void on_stop(auto& ctx) { ctx.body().forward_speed = 0.0f; }
};

/// Drives slower, turning at each of a few waypoints.
struct robot::goto_location_waypoints {
    unsigned ticks = 0;
    void update(auto& ctx) {
        auto& b = ctx.body();
        b.drive_target = ctx.params().location;
        b.forward_speed = 0.3f;
        b.turn_rate = (++ticks % 20u) < 5u ? 0.6f : 0.0f;
    }
    void on_stop(auto& ctx) {
        ctx.body().forward_speed = 0.0f;
        ctx.body().turn_rate = 0.0f;
    }
};

/// Slows down as the cup comes close.
struct robot::approach_object_1 {
    void update(auto& ctx) {
        const auto d = ctx.memory().value(robot::mem::cup_distance);
        ctx.body().forward_speed = d && *d > 0.05 ? static_cast<float>(*d < 0.5 ? *d : 0.5) : 0.0f;
    }
    void on_stop(auto& ctx) { ctx.body().forward_speed = 0.0f; }
};

struct robot::close_gripper_1 {
    void update(auto& ctx) { ctx.body().gripper_closed = true; }
};

// Composite implementations: their children do the work.
struct robot::grab_object_1 {};
struct robot::walk_and_grab_1 {};
struct robot::follow_me_1 {};

namespace firmware {

using executive = borg::executive<robot::walk_and_grab, body>;

/// The executive, a static object of main.cpp.
extern executive exec;

}  // namespace firmware

// tick.cpp: the only code that starts and ticks the graph.
void firmware_start();
void firmware_tick(double now);
