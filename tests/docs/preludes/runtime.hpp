// What the README's runtime snippet (config/behaviors.config and
// tests/docs/configs/fetch.config, namespace robot) takes for granted: the
// body it drives, a camera, a log, and the implementations of walk_and_grab's
// graph that it does not show (an implementation without update() is valid).
#include "behaviors.hpp"

#include <string_view>

struct my_body {
    void drive_towards(robot::location) {}
};
inline my_body body;

struct camera_type {
    bool sees_cup() const { return true; }
};
inline camera_type camera;

void log(std::string_view child, std::string_view reason);

struct robot::goto_location_waypoints {};
struct robot::walk_and_grab_1 {};
struct robot::grab_object_1 {};
struct robot::approach_object_1 {};
struct robot::close_gripper_1 {};
