// What the README's Pioneer snippet (examples/fetch_cup/behaviors.config with
// config/pioneer.config, namespace robot) takes for granted: the generated
// header and the executive, a clock, and the implementations of
// walk_and_grab's graph (an implementation without update() is valid).
#include "behaviors.hpp"

#include <borg/executive.hpp>

#include <cstdio>
#include <string>
#include <utility>

double now();

struct robot::goto_location_direct {};
struct robot::goto_location_waypoints {};
struct robot::walk_and_grab_1 {};
struct robot::grab_object_1 {};
struct robot::open_gripper_1 {};
struct robot::approach_object_1 {};
struct robot::close_gripper_1 {};
