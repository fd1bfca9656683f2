// The architecture's example A.2: walk_and_grab runs grab (grab_object,
// object "cup", stop on exception), then walk_to_kitchen (goto_location,
// location kitchen, precondition grab.is_finished()). The test plays the
// robot's perception by writing memory.
#include "implementations.hpp"

#include <string>
#include <vector>

#include <doctest/doctest.h>

using strings = std::vector<std::string>;

namespace {

using a2_exec = rtt::logged_executive<rt::walk_and_grab>;

/// What perception reports at time t.
void see(a2_exec& exec, double t, bool holding, rt::location where) {
    auto& m = exec.memory();
    m.write<rt::keys::cup_visible>(true, t);
    m.write<rt::keys::cup_holding>(holding, t);
    m.write<rt::keys::locations>(where, t);
    m.write<rt::keys::robot_battery>(12.5, t);
}

}  // namespace

TEST_CASE("example A.2: walk_and_grab grabs the cup, then walks to the kitchen") {
    static_assert(borg::declaration_at<0>(rt::walk_and_grab_1_declaration::children).stop_on_exception);
    static_assert(borg::declaration_at<1>(rt::walk_and_grab_1_declaration::children).params.location ==
                  rt::location::kitchen);
    rtt::reset();
    a2_exec exec;
    exec.start();

    see(exec, 0.0, false, rt::location::hallway);
    exec.tick(0.0);  // grab starts; approach starts and finishes (visible, and was ever not holding); closegripper starts
    CHECK(exec.find("walk_and_grab/grab")->status == borg::status::running);
    CHECK(exec.find("walk_and_grab/grab")->implementation == "grab_object_1");
    CHECK(exec.find("walk_and_grab/grab/approach")->status == borg::status::finished);
    CHECK(exec.find("walk_and_grab/grab/closegripper")->status == borg::status::running);
    CHECK(exec.find("walk_and_grab/walk_to_kitchen")->status == borg::status::idle);

    see(exec, 0.1, true, rt::location::hallway);
    exec.tick(0.1);  // closegripper finishes
    see(exec, 0.2, true, rt::location::hallway);
    exec.tick(0.2);  // grab finishes; walk_to_kitchen starts
    CHECK(exec.find("walk_and_grab/grab")->status == borg::status::finished);
    CHECK(exec.find("walk_and_grab/walk_to_kitchen")->status == borg::status::running);
    see(exec, 0.3, true, rt::location::kitchen);
    exec.tick(0.3);  // walk_to_kitchen finishes
    see(exec, 0.4, true, rt::location::kitchen);
    exec.tick(0.4);  // and so does walk_and_grab

    CHECK(exec.status() == borg::status::finished);
    CHECK_FALSE(exec.failed());
    CHECK(rtt::lines_starting("start ") == strings{
                                               "start walk_and_grab [walk_and_grab_1]",
                                               "start grab [grab_object_1]",
                                               "start approach [approach_object_1]",
                                               "start closegripper [close_gripper_1]",
                                               "start walk_to_kitchen [goto_location_direct]",
                                           });
    CHECK(rtt::lines_starting("finish ") == strings{
                                                "finish approach",
                                                "finish closegripper",
                                                "finish grab",
                                                "finish walk_to_kitchen",
                                                "finish walk_and_grab",
                                            });
    CHECK(rtt::position("finish grab") < rtt::position("start walk_to_kitchen [goto_location_direct]"));
    CHECK(rtt::lines_starting("failure").empty());
    CHECK(rtt::lines_starting("exception").empty());
    CHECK(exec.selector<rt::grab_object>().stats(0).successes == 1);
}

TEST_CASE("example A.2: the table turns out empty while grabbing; grab fails, is stopped, no walk") {
    rtt::reset();
    a2_exec exec;
    exec.start();
    see(exec, 0.0, false, rt::location::hallway);
    exec.tick(0.0);
    REQUIRE(exec.find("walk_and_grab/grab/closegripper")->status == borg::status::running);

    see(exec, 0.1, false, rt::location::hallway);
    exec.memory().write<rt::keys::emptytable>(true, 0.1);
    exec.tick(0.1);
    const auto grab = exec.find("walk_and_grab/grab");
    REQUIRE(grab);
    CHECK(grab->status == borg::status::stopped);
    CHECK(grab->failed);
    REQUIRE(grab->reasons.size() == 1);
    CHECK(grab->reasons[0].kind == borg::failure_reason::exception);
    CHECK(grab->reasons[0].text == "m.isnow(emptytable == true)");
    CHECK(rtt::position("stop closegripper (its parent stopped)") < rtt::position("stop grab (exception)"));
    CHECK(rtt::ctl.a2_exceptions == std::vector<rtt::failed_entry>{{"grab", {"m.isnow(emptytable == true)"}}});
    CHECK(rtt::ctl.a2_running.empty());

    // the cup is in the gripper after all and the robot is in the kitchen: grab stays stopped
    for (double t = 0.2; t < 2.0; t += 0.1) {
        see(exec, t, true, rt::location::kitchen);
        exec.tick(t);
    }
    CHECK(exec.find("walk_and_grab/grab")->status == borg::status::stopped);
    CHECK(exec.find("walk_and_grab/walk_to_kitchen")->status == borg::status::idle);
    CHECK(rtt::lines_starting("start walk_to_kitchen").empty());
    CHECK(exec.status() == borg::status::running);
    CHECK_FALSE(exec.failed());  // the caller (here: nobody) decides what grab's failure means
    CHECK(exec.selector<rt::grab_object>().stats(0).plays == 1);
    CHECK(exec.selector<rt::grab_object>().stats(0).successes == 0);
}
