// The header borg-gen makes of config/behaviors.config, included first and
// on its own, then used as a program would.
#include "behaviors.hpp"

#include <boost/pfr.hpp>
#include <doctest/doctest.h>

#include <string_view>
#include <type_traits>

namespace {

// An evaluation environment with every key written just now.
struct environment {
    robot::location where = robot::location::hallway;
    bool holding = false;
    bool visible = false;
    bool stalled = false;
    double battery = 12.5;
    robot::goto_location_params goto_params{};
    bool closegripper_finished = false;

    template <class Key>
    borg::maybe<borg::expr::condition_value_t<typename Key::type>> read() const {
        if constexpr (std::is_same_v<Key, robot::keys::locations>) return borg::expr::known(where);
        else if constexpr (std::is_same_v<Key, robot::keys::cup_holding>) return borg::expr::known(holding);
        else if constexpr (std::is_same_v<Key, robot::keys::cup_visible>) return borg::expr::known(visible);
        else if constexpr (std::is_same_v<Key, robot::keys::robot_stalled>) return borg::expr::known(stalled);
        else if constexpr (std::is_same_v<Key, robot::keys::robot_battery>) return borg::expr::known(battery);
        else return {};
    }
    template <class Key>
    bool fresh() const { return true; }
    const robot::goto_location_params& params() const { return goto_params; }
    template <borg::fixed_string Name>
    borg::child_state child() const {
        if constexpr (Name == borg::fixed_string{"closegripper"}) return {false, closegripper_finished, false};
        else return {};
    }
    template <class Query>
    bool wasever(const Query&) const { return false; }
};

}  // namespace

TEST_CASE("enumerations carry their names as written") {
    CHECK(borg::enum_name(robot::location::living_room) == "living room");
    CHECK(borg::enum_from_name<robot::location>("hallway") == robot::location::hallway);
    CHECK_FALSE(borg::enum_from_name<robot::location>("garage").has_value());
}

TEST_CASE("the memory schema lists every key with its type and freshness") {
    using keys = robot::memory_schema::keys;
    static_assert(keys::size == 8);
    static_assert(std::is_same_v<robot::keys::locations::type, robot::location>);
    static_assert(std::is_same_v<robot::keys::robot_battery::type, double>);
    CHECK(robot::keys::cup_visible::freshness == 0.5);
    CHECK(robot::keys::cup_holding::freshness == 5.0);
    CHECK(robot::keys::robot_battery::name == "robot.battery");
    static_assert(std::is_same_v<borg::key_named_t<robot::memory_schema, "cup.holding">, robot::keys::cup_holding>);
}

TEST_CASE("parameter structs are aggregates: designated initializers and Boost.PFR") {
    constexpr robot::goto_location_params p{.location = robot::location::kitchen};
    static_assert(std::is_aggregate_v<robot::goto_location_params>);
    static_assert(boost::pfr::tuple_size_v<robot::goto_location_params> == 1);
    CHECK(boost::pfr::get<0>(p) == robot::location::kitchen);
    const robot::grab_object_params g{.object = "cup"};
    CHECK(boost::pfr::get<0>(g).view() == "cup");
}

TEST_CASE("the catalog ab makes a behavior with its parameters") {
    constexpr auto kitchen = robot::ab.goto_location({.location = robot::location::kitchen});
    static_assert(std::is_same_v<decltype(kitchen)::behavior, robot::goto_location>);
    static_assert(kitchen.params.location == robot::location::kitchen);
    const auto grab = robot::ab.grab_object({.object = "cup"});
    CHECK(grab.params.object.view() == "cup");
}

TEST_CASE("each behavior lists its implementations, one named <behavior>_1 when none is listed") {
    using goto_impls = robot::goto_location::implementations;
    static_assert(goto_impls::size == 2);
    static_assert(std::is_same_v<goto_impls, borg::type_list<robot::goto_location_direct_declaration,
                                                              robot::goto_location_waypoints_declaration>>);
    static_assert(robot::follow_me::implementations::size == 1);
    CHECK(robot::follow_me_1_declaration::name == "follow_me_1");
    CHECK(robot::goto_location::selector == borg::selector_kind::interval_estimation);
    CHECK(robot::goto_location::timeout == 60.0);
    CHECK(robot::follow_me::timeout == borg::no_timeout);
}

TEST_CASE("postconditions and exceptions are typed conditions with their text and place") {
    environment env;
    env.goto_params.location = robot::location::kitchen;
    CHECK(robot::goto_location::postcondition.text == "m.isnow(locations == self.location)");
    CHECK(robot::goto_location::postcondition.where == "behaviors.config:24:20");
    CHECK_FALSE(robot::goto_location::postcondition.holds(env));
    env.where = robot::location::kitchen;
    CHECK(robot::goto_location::postcondition.holds(env));

    const auto& stalled = borg::declaration_at<0>(robot::goto_location::exceptions);
    CHECK(stalled.text == "m.isnow(robot.stalled == true)");
    CHECK_FALSE(stalled.holds(env));
    env.stalled = true;
    CHECK(stalled.holds(env));

    CHECK_FALSE(robot::grab_object::postcondition.holds(env));
    env.closegripper_finished = true;
    CHECK(robot::grab_object::postcondition.holds(env));

    CHECK_FALSE(robot::follow_me::postcondition.holds(env));
}

TEST_CASE("children declared in behaviors.config: behavior, parameters, precondition, stop on exception") {
    constexpr auto& children = robot::walk_and_grab_1_declaration::children;
    static_assert(std::remove_cvref_t<decltype(children)>::size == 2);
    constexpr auto& grab = borg::declaration_at<0>(children);
    constexpr auto& walk = borg::declaration_at<1>(children);
    static_assert(std::is_same_v<std::remove_cvref_t<decltype(grab)>::behavior, robot::grab_object>);
    static_assert(std::is_same_v<std::remove_cvref_t<decltype(walk)>::behavior, robot::goto_location>);
    CHECK(grab.name == "grab");
    CHECK(grab.stop_on_exception);
    CHECK(grab.params.object.view() == "cup");
    CHECK(walk.name == "walk_to_kitchen");
    CHECK_FALSE(walk.stop_on_exception);
    CHECK(walk.params.location == robot::location::kitchen);
    CHECK(walk.precondition.text == "self.grab.is_finished()");
    static_assert(borg::reads_child_status_v<decltype(walk.precondition.expression)>);
    static_assert(!robot::goto_location_direct_declaration::children_declared);
}
