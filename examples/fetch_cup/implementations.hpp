// examples/fetch_cup/implementations.hpp - the fetch-the-cup implementations,
// written once for the host demo (examples/fetch_cup/main.cpp, generated
// namespace fetch) and the robot firmware (firmware/robot/main.cpp,
// generated namespace robot, the same behaviors without follow_me).
//
//   #include "behaviors.hpp"              // borg-gen's header: namespace fetch
//
//   struct robot_body { ... };            // the executive's body (below)
//   template <class F>
//   void fetch_cup_user_code(F&& f) { f(); }
//   namespace fetch_cup_ns = fetch;       // the generated namespace, by this name
//   #include "implementations.hpp"
//
// The includer names its generated namespace by the namespace alias
// fetch_cup_ns, at global scope, before the include: borg-gen declares the
// implementations (`struct goto_location_direct;`) in that namespace, and
// this header defines them through the alias (`struct
// fetch_cup_ns::goto_location_direct { ... }`), with the memory keys
// (fetch_cup_ns::mem) and the children (fetch_cup_ns::children) of the same
// header. Include it once per program, at global scope, after the generated
// header.
//
// The includer also declares fetch_cup_user_code(f), the hook every
// implementation's own code runs in (its update() and on_start()): it must
// call f() once. The host's just calls it; the firmware's counts the core
// clock it takes apart from borg's (firmware/measure.hpp, part::user). The
// longer updates are a [[gnu::noinline]] step(ctx) of their type, so their
// code stays out of borg's tick functions and its symbols are the
// implementation types' (benchmarks/firmware_measure.py counts those as the
// application's).
//
// The body (ctx.body(), the executive's Body) must have, checked at the
// first use by the concept fetch_cup_impl::body_interface:
//   bool act(borg::body::pioneer_action a)   OPEN and CLOSE of the gripper
//   void set_velocity(double v, double w)   m/s and rad/s
//   where(fetch_cup_ns::location l) const   -> std::optional<borg::sim::vec2>:
//                                            the location's position in the
//                                            world frame, none if the world
//                                            has no such location
//   walls() const                           -> a range of borg::sim::segment:
//                                            the world's walls and furniture
// The host's reads the world file (borg::sim::world); the firmware's has
// the apartment as constants.
//
// Memory: pose_x, pose_y, pose_th (the robot's pose in the world frame,
// written by perception, fresh for 0.5 s), sonar_front and cup_bearing. The
// door positions in goto_location_waypoints are those of the apartment
// (sim/worlds/apartment.world). Nothing here allocates, throws or uses
// RTTI; the geometry is borg::sim's (borg/sim/geometry.hpp: <cmath> only).
#pragma once

#include <borg/body/pioneer_commands.hpp>
#include <borg/sim/geometry.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <concepts>
#include <cstddef>
#include <numbers>
#include <optional>
#include <ranges>
#include <type_traits>

namespace fetch_cup_impl {

using borg::sim::pose2;
using borg::sim::segment;
using borg::sim::vec2;

/// What the implementations ask of the body (the top comment says what each does).
template <class B>
concept body_interface = requires(B& b, const B& cb, fetch_cup_ns::location l) {
    { b.act(borg::body::actions::OPEN) } -> std::convertible_to<bool>;
    b.set_velocity(0.0, 0.0);
    { cb.where(l) } -> std::same_as<std::optional<vec2>>;
    { cb.walls() } -> std::ranges::input_range;
    requires std::convertible_to<std::ranges::range_reference_t<decltype(cb.walls())>, const segment&>;
};

/// The body of ctx, checked against body_interface.
template <class Ctx>
auto& body_of(Ctx& ctx) {
    static_assert(body_interface<std::remove_cvref_t<decltype(ctx.body())>>,
                  "examples/fetch_cup/implementations.hpp: the executive's body needs act(action), "
                  "set_velocity(v, w), where(location) -> std::optional<borg::sim::vec2> and walls() -> a range of "
                  "borg::sim::segment (see the header's top comment)");
    return ctx.body();
}

/// An angle in (-pi, pi].
inline double wrap(double a) {
    while (a > std::numbers::pi) a -= 2 * std::numbers::pi;
    while (a <= -std::numbers::pi) a += 2 * std::numbers::pi;
    return a;
}

/// The robot's pose in the world frame, as perception last wrote it (fresh).
template <class Ctx>
std::optional<pose2> pose_of(Ctx& ctx) {
    const auto& m = ctx.memory();
    const auto x = m.value(fetch_cup_ns::mem::pose_x);
    const auto y = m.value(fetch_cup_ns::mem::pose_y);
    const auto th = m.value(fetch_cup_ns::mem::pose_th);
    if (!x || !y || !th || ctx.now() - m.written_at(fetch_cup_ns::mem::pose_x) > 0.5) return std::nullopt;
    return pose2{*x, *y, *th};
}

/// Turn towards `goal` on the spot, then drive to it steering. True once within `tolerance`.
struct steering {
    bool turning = true;
    double distance = 0;
    template <class Ctx>
    bool drive(Ctx& ctx, vec2 goal, double tolerance) {
        auto& body = body_of(ctx);
        const auto p = pose_of(ctx);
        if (!p) {
            body.set_velocity(0, 0);
            return false;
        }
        const double dx = goal.x - p->x, dy = goal.y - p->y;
        distance = std::hypot(dx, dy);
        if (distance < tolerance) return true;
        const double err = wrap(std::atan2(dy, dx) - p->th);
        if (turning && std::fabs(err) < 0.06) turning = false;
        if (!turning && std::fabs(err) > 0.7) turning = true;
        if (turning) {
            body.set_velocity(0, std::clamp(1.5 * err, -0.8, 0.8));
            return false;
        }
        body.set_velocity(std::clamp(0.8 * distance, 0.06, 0.45), std::clamp(2.0 * err, -0.6, 0.6));
        return false;
    }
};

/// The apartment's rooms (sim/worlds/apartment.world): 0 hallway, 1 kitchen, 2 living room.
inline int room_of(vec2 p) { return p.y < 2.0 ? 0 : (p.x < 4.0 ? 1 : 2); }

// A parent fails when a child's failure lasts: a child that failed in its
// update() is retried with its next implementation (retry_next) at its next
// tick, so a failure seen for one tick only is not final.
template <std::size_t N>
struct failure_watch {
    std::array<bool, N> seen{};
    bool lasting(std::size_t i, bool failed_now) {
        const bool r = failed_now && seen[i];
        seen[i] = failed_now;
        return r;
    }
};

}  // namespace fetch_cup_impl

// ------------------------------------------------------------ implementations

// Turn towards the goal, then drive straight at it: quick where nothing is in
// the way, and fails where a wall is (the sonar, or the map, shows it close
// ahead: it stops before touching it).
struct fetch_cup_ns::goto_location_direct {
    fetch_cup_impl::steering s;
    bool blocked = false;
    /// A wall ahead closer than 15 cm to the robot's body (radius 0.25 m), by the map.
    template <class Ctx>
    static bool wall_ahead(Ctx& ctx) {
        const auto p = fetch_cup_impl::pose_of(ctx);
        if (!p) return false;
        for (const borg::sim::segment& wall : fetch_cup_impl::body_of(ctx).walls()) {
            const borg::sim::vec2 c = borg::sim::closest_point(wall, p->position());
            if (borg::sim::distance(c, p->position()) < 0.40 && p->to_local(c).x > 0.05) return true;
        }
        return false;
    }
    void update(auto& ctx) { fetch_cup_user_code([&] { step(ctx); }); }
    [[gnu::noinline]] void step(auto& ctx) {  // out of line: its code is the application's, not in borg's tick
        auto& body = fetch_cup_impl::body_of(ctx);
        const auto goal = body.where(ctx.params().location);
        if (!goal) return ctx.set_failed("no such location in the world");
        if (blocked) return body.set_velocity(0, 0);
        if (s.drive(ctx, *goal, 0.08)) return body.set_velocity(0, 0);
        const auto front = ctx.memory().value(fetch_cup_ns::mem::sonar_front);
        if (!s.turning && s.distance > 0.4 && ((front && *front < 0.3) || wall_ahead(ctx))) {
            blocked = true;
            body.set_velocity(0, 0);
            ctx.set_failed("a wall is in the way");
        }
    }
};

// A path through the doors: to the door of the room the robot is in, through
// it, then to the goal.
struct fetch_cup_ns::goto_location_waypoints {
    std::array<borg::sim::vec2, 4> path{};
    std::size_t size = 0, next = 0;
    bool planned = false;
    fetch_cup_impl::steering s;
    void plan(borg::sim::vec2 from, borg::sim::vec2 goal) {
        const int a = fetch_cup_impl::room_of(from), b = fetch_cup_impl::room_of(goal);
        if (a != b) {
            if (a + b == 1) {  // hallway - kitchen, door at x 2.0
                path[size++] = {2.0, a == 0 ? 1.4 : 2.6};
                path[size++] = {2.0, a == 0 ? 2.6 : 1.4};
            } else if (a + b == 2) {  // hallway - living room, door at x 6.6
                path[size++] = {6.6, a == 0 ? 1.4 : 2.6};
                path[size++] = {6.6, a == 0 ? 2.6 : 1.4};
            } else {  // kitchen - living room, door at y 4.5
                path[size++] = {a == 1 ? 3.4 : 4.6, 4.5};
                path[size++] = {a == 1 ? 4.6 : 3.4, 4.5};
            }
        }
        path[size++] = goal;
    }
    void update(auto& ctx) { fetch_cup_user_code([&] { step(ctx); }); }
    [[gnu::noinline]] void step(auto& ctx) {  // out of line: its code is the application's, not in borg's tick
        auto& body = fetch_cup_impl::body_of(ctx);
        const auto goal = body.where(ctx.params().location);
        if (!goal) return ctx.set_failed("no such location in the world");
        if (!planned) {
            const auto p = fetch_cup_impl::pose_of(ctx);
            if (!p) return;
            plan(p->position(), *goal);
            planned = true;
        }
        const bool last = next + 1 == size;
        if (s.drive(ctx, path[next], last ? 0.08 : 0.15)) {
            if (last) return body.set_velocity(0, 0);
            ++next;
            s.turning = true;
        }
    }
};

struct fetch_cup_ns::open_gripper_1 {
    void on_start(auto& ctx) { fetch_cup_user_code([&] { fetch_cup_impl::body_of(ctx).act(borg::body::actions::OPEN); }); }
    void update(auto& ctx) { fetch_cup_user_code([&] { fetch_cup_impl::body_of(ctx).set_velocity(0, 0); }); }
};

// Creep towards the cup (steering by its bearing when perception sees it)
// until it breaks the inner beam.
struct fetch_cup_ns::approach_object_1 {
    void update(auto& ctx) { fetch_cup_user_code([&] { step(ctx); }); }
    [[gnu::noinline]] void step(auto& ctx) {  // out of line: its code is the application's, not in borg's tick
        const auto& m = ctx.memory();
        auto& body = fetch_cup_impl::body_of(ctx);
        const auto bearing = m.value(fetch_cup_ns::mem::cup_bearing);
        if (bearing && ctx.now() - m.written_at(fetch_cup_ns::mem::cup_bearing) <= 0.5) {
            body.set_velocity(std::fabs(*bearing) < 0.3 ? 0.06 : 0.0, std::clamp(1.5 * *bearing, -0.4, 0.4));
        } else {
            body.set_velocity(0.06, 0.0);
        }
    }
};

struct fetch_cup_ns::close_gripper_1 {
    void on_start(auto& ctx) { fetch_cup_user_code([&] { fetch_cup_impl::body_of(ctx).act(borg::body::actions::CLOSE); }); }
    void update(auto& ctx) { fetch_cup_user_code([&] { fetch_cup_impl::body_of(ctx).set_velocity(0, 0); }); }
};

struct fetch_cup_ns::grab_object_1 {
    fetch_cup_impl::failure_watch<1> w;
    void update(auto& ctx) { fetch_cup_user_code([&] { step(ctx); }); }
    [[gnu::noinline]] void step(auto& ctx) {  // out of line: its code is the application's, not in borg's tick
        if (w.lasting(0, ctx.child(fetch_cup_ns::children::grab_object_1::approach).failed()))
            ctx.set_failed("approach failed");
    }
};

struct fetch_cup_ns::walk_and_grab_1 {
    fetch_cup_impl::failure_watch<2> w;
    void update(auto& ctx) { fetch_cup_user_code([&] { step(ctx); }); }
    [[gnu::noinline]] void step(auto& ctx) {  // out of line: its code is the application's, not in borg's tick
        if (w.lasting(0, ctx.child(fetch_cup_ns::children::walk_and_grab_1::grab).failed()))
            ctx.set_failed("grab failed");
        if (w.lasting(1, ctx.child(fetch_cup_ns::children::walk_and_grab_1::walk_to_kitchen).failed()))
            ctx.set_failed("walk_to_kitchen failed");
    }
};

struct fetch_cup_ns::fetch_cup_1 {
    fetch_cup_impl::failure_watch<2> w;
    void update(auto& ctx) { fetch_cup_user_code([&] { step(ctx); }); }
    [[gnu::noinline]] void step(auto& ctx) {  // out of line: its code is the application's, not in borg's tick
        if (w.lasting(0, ctx.child(fetch_cup_ns::children::fetch_cup_1::to_table).failed()))
            ctx.set_failed("to_table failed");
        if (w.lasting(1, ctx.child(fetch_cup_ns::children::fetch_cup_1::deliver).failed()))
            ctx.set_failed("deliver failed");
    }
};
