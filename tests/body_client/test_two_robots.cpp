// Two simulated Pioneers from one executive, in-process, on one simulated
// clock: the body's pioneer(0) writes its state under "left.", pioneer(1)
// under "right." (robot_keys<"left.", "right.">, the config generated with
// borg_pioneer_config(left. ...) and (right. ...)). One behavior drives
// pioneer(0) ahead until m.isnow(left.robot.x >= 1.0), its sibling turns
// pioneer(1) until m.isnow(right.robot.th >= pi/2); both finish, and each
// simulator received only its own robot's commands.
#include <cmath>
#include <cstdint>
#include <numbers>
#include <string_view>

#include <doctest/doctest.h>

#include "borg/body/body_controller.hpp"
#include "borg/body/robot_keys.hpp"
#include "borg/executive.hpp"
#include "client_test_util.hpp"
#include "two_robots.hpp"

using namespace client_test;
using namespace borg::body::actions;

// The implementations of tests/body_client/two_robots.config.
// A finished behavior leaves its robot's last set point: the parent stops
// each robot when its child has finished.
struct two::both_robots_1 {
    void update(auto& ctx) {
        if (ctx.child(two::children::both_robots_1::drive).finished()) ctx.body().pioneer(0).stop();
        if (ctx.child(two::children::both_robots_1::turn).finished()) ctx.body().pioneer(1).stop();
    }
};
struct two::drive_left_ahead_1 {
    void update(auto& ctx) { ctx.body().pioneer(0).act(MOVEFORWARD, 0.4); }
};
struct two::turn_right_quarter_1 {
    void update(auto& ctx) { ctx.body().pioneer(1).act(TURNLEFT, 0.6); }
};

namespace {

constexpr auto vel = static_cast<std::uint8_t>(arcos::command::vel);
constexpr auto rvel = static_cast<std::uint8_t>(arcos::command::rvel);

/// The values of the motion commands of one number a simulator received in its session.
std::vector<std::int16_t> values_of(const command_log& log, arcos::command c) {
    std::vector<std::int16_t> out;
    for (const auto& r : log.of(c)) out.push_back(r.value);
    return out;
}

/// f.template operator()<K>() for each key K of the list.
template <class... K, class F>
void for_each_key(borg::type_list<K...>, F&& f) {
    (f.template operator()<K>(), ...);
}

bool all_zero(const std::vector<std::int16_t>& v) {
    for (const auto x : v) {
        if (x != 0) return false;
    }
    return true;
}

}  // namespace

TEST_CASE("robot_keys: prefixed names and the schema check") {
    using schema = two::memory_schema;
    static_assert(borg::body::declares_robot_keys_v<schema, "left.">);
    static_assert(borg::body::declares_robot_keys_v<schema, "right.">);
    static_assert(!borg::body::declares_robot_keys_v<schema, "">);        // no plain keys here
    static_assert(!borg::body::declares_robot_keys_v<schema, "rigth.">);  // a typo declares nothing
    static_assert(borg::body::join(borg::fixed_string{"left."}, borg::fixed_string{"robot.x"}).view() == "left.robot.x");
    static_assert(borg::body::distinct_prefixes(borg::body::robot_keys<"left.", "right.">{}));
    static_assert(!borg::body::distinct_prefixes(borg::body::robot_keys<"left.", "left.">{}));

    // Each prefixed copy of config/pioneer.config declares exactly the keys
    // robot_memory.hpp writes (robot_key_names), once.
    std::size_t left = 0, right = 0, other = 0;
    for_each_key(schema::keys{}, [&]<class K>() {
        const std::string_view name = K::name;
        if (borg::body::is_robot_key(name, "left.")) ++left;
        else if (borg::body::is_robot_key(name, "right.")) ++right;
        else ++other;
    });
    CHECK(left == borg::body::robot_key_names.size());
    CHECK(right == borg::body::robot_key_names.size());
    CHECK(other == 0);
}

TEST_CASE("two simulated Pioneers, one executive: pioneer(0) drives ahead, pioneer(1) turns, each on its own keys") {
    double t = 100.0;  // the one clock of both connections
    sim_rig a{t, {.enable_motors = true}};
    sim_rig b{t, {.enable_motors = true}};
    const auto step = [&](double dt) {
        a.link.step(dt);
        b.link.step(dt);
        t += dt;
    };
    REQUIRE(a.conn.connect([&] { step(0.01); }));
    REQUIRE(b.conn.connect([&] { step(0.01); }));

    body::body_controller body{body::robot_keys<"left.", "right.">{}, a.conn, b.conn};
    static_assert(decltype(body)::size == 2);
    borg::executive<two::both_robots, decltype(body)> exec{body};
    const std::size_t a_from = a.log.all.size();
    const std::size_t b_from = b.log.all.size();

    const double start = t;
    exec.start({});
    for (int i = 0; i != 3000 && exec.status() == borg::status::running; ++i) {  // at most 30 s
        step(0.01);
        body.update(exec.memory());
        exec.tick(body.now());
    }
    const double took = t - start;
    body.pioneer(0).stop();
    body.pioneer(1).stop();
    for (int i = 0; i != 200; ++i) {  // the stops go out; both settle
        step(0.01);
        body.update(exec.memory());
    }

    REQUIRE(exec.status() == borg::status::finished);
    CHECK_FALSE(exec.failed());
    CHECK(took < 10.0);
    const auto& m = exec.memory();

    // Each behavior's postcondition held on its own robot's keys, and the
    // keys say what each simulator did.
    const double lx = *m.value(two::mem::left_robot_x);
    const double rth = *m.value(two::mem::right_robot_th);
    CHECK(lx >= 1.0);
    CHECK(lx < 1.3);
    CHECK(std::fabs(*m.value(two::mem::left_robot_th)) < 0.02);
    CHECK(rth >= std::numbers::pi / 2);
    CHECK(rth < std::numbers::pi / 2 + 0.3);
    CHECK(std::fabs(*m.value(two::mem::right_robot_x)) < 0.02);
    CHECK(a.bot.odometry().x == doctest::Approx(lx).epsilon(0.01));
    CHECK(b.bot.odometry().th == doctest::Approx(rth).epsilon(0.01));
    CHECK(std::fabs(b.bot.odometry().x) < 0.02);
    CHECK(*m.value(two::mem::left_robot_connected));
    CHECK(*m.value(two::mem::right_robot_connected));
    CHECK(m.value(two::mem::left_robot_sonar, 0).has_value());
    CHECK(m.value(two::mem::right_robot_sonar, 0).has_value());

    // The commands each simulator received are only its own: VEL 400 (and
    // the stop) to the left one, which never turned; RVEL to the right one,
    // which never drove.
    const auto a_vel = values_of(a.log, arcos::command::vel);
    const auto a_rvel = values_of(a.log, arcos::command::rvel);
    const auto b_vel = values_of(b.log, arcos::command::vel);
    const auto b_rvel = values_of(b.log, arcos::command::rvel);
    REQUIRE_FALSE(a_vel.empty());
    REQUIRE_FALSE(b_rvel.empty());
    CHECK(a_vel.front() == 400);
    CHECK(all_zero(a_rvel));
    CHECK(all_zero(b_vel));
    bool b_turned = false;
    for (const auto r : b_rvel) b_turned = b_turned || r == 34;  // 0.6 rad/s in whole deg/s
    CHECK(b_turned);
    std::size_t a_turns = 0, b_drives = 0;  // over every command each received since the executive started
    for (std::size_t i = a_from; i < a.log.all.size(); ++i) a_turns += a.log.all[i].number == rvel && a.log.all[i].value != 0;
    for (std::size_t i = b_from; i < b.log.all.size(); ++i) b_drives += b.log.all[i].number == vel && b.log.all[i].value != 0;
    CHECK(a_turns == 0);
    CHECK(b_drives == 0);
    CHECK(a.bot.velocity() == doctest::Approx(0.0));
    CHECK(b.bot.rot_velocity() == doctest::Approx(0.0));
}

TEST_CASE("two Pioneers: each unit writes every key of its prefix, stamped on the body's clock, none of the other's") {
    double t = 50.0;
    sim_rig a{t, {.enable_motors = true}};
    sim_rig b{t, {.enable_motors = true}};
    const auto step = [&](double dt) {
        a.link.step(dt);
        b.link.step(dt);
        t += dt;
    };
    REQUIRE(a.conn.connect([&] { step(0.01); }));
    body::body_controller body{body::robot_keys<"left.", "right.">{}, a.conn, b.conn};
    borg::executive<two::both_robots, decltype(body)> exec{body};
    auto& m = exec.memory();

    // Only the left robot connected: its keys are written, the right ones never.
    for (int i = 0; i != 100; ++i) {
        step(0.01);
        body.update(m);
    }
    CHECK(m.value(two::mem::left_robot_x).has_value());
    CHECK(*m.value(two::mem::left_robot_connected));
    CHECK(m.written_at(two::mem::left_robot_x) > 50.0);
    CHECK(m.written_at(two::mem::left_robot_x) <= t);
    CHECK_FALSE(m.value(two::mem::right_robot_x).has_value());
    CHECK_FALSE(*m.value(two::mem::right_robot_connected));  // written on every update: not connected

    // Then the right one too, with the gripper's tails: every key of both prefixes is written.
    b.conn.start();
    for (int i = 0; i != 500 && !b.conn.connected(); ++i) {
        step(0.01);
        body.update(m);
    }
    REQUIRE(b.conn.connected());
    for (int i = 0; i != 200; ++i) {
        step(0.01);
        body.update(m);
    }
    std::size_t unwritten = 0;
    for_each_key(two::memory_schema::keys{}, [&]<class K>() {
        bool written = false;
        if constexpr (borg::array_key<K>) {
            for (std::size_t i = 0; i != K::extent; ++i) written = written || m.value(K{}, i).has_value();
        } else {
            written = m.value(K{}).has_value();
        }
        if (!written) {
            ++unwritten;
            MESSAGE("never written: ", K::name);
        }
    });
    CHECK(unwritten == 0);
    CHECK(*m.value(two::mem::right_robot_connected));
    CHECK(m.written_at(two::mem::right_robot_x) <= body.now());  // stamped on the body's clock, at a recent SIP
    CHECK(m.written_at(two::mem::right_robot_x) > body.now() - 0.2);
}
