// Children: declared order, depth first, finished stays finished, restart,
// stop, parameters, what the context reports, find and for_each_instance.
#include "implementations.hpp"

#include <span>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include <doctest/doctest.h>

using strings = std::vector<std::string>;

TEST_CASE("children run in declared order; an idle child starts when its precondition holds") {
    rtt::reset();
    rtt::logged_executive<rt::seq_parent> exec;
    exec.start();
    exec.tick(0.0);
    // zeta, alpha, mid as declared (not by name); alpha's precondition zeta.running()
    // sees zeta started earlier in the same tick; mid waits for seq.go.
    CHECK(rtt::events == strings{
                             "start seq_parent [seq_parent_1]",
                             "start zeta [seq_z_1]",
                             "update seq_z",
                             "start alpha [seq_a_1]",
                             "update seq_a",
                             "update seq_parent",
                         });
    CHECK(exec.find("seq_parent/mid")->status == borg::status::idle);

    rtt::events.clear();
    exec.memory().write<rt::keys::seq_go>(true, 1.0);
    exec.tick(1.0);
    CHECK(rtt::events == strings{
                             "update seq_z",
                             "update seq_a",
                             "start mid [seq_m_1]",
                             "update seq_m",
                             "update seq_parent",
                         });
}

TEST_CASE("a started child is ticked in the same tick, depth first (children declared in C++)") {
    static_assert(!rt::deep_parent_1_declaration::children_declared);
    static_assert(borg::child_count_v<rt::deep_parent_1_declaration> == 2);
    static_assert(std::is_same_v<borg::child_behaviors_t<rt::deep_parent_1_declaration>,
                                 borg::type_list<rt::deep_mid, rt::deep_other>>);
    rtt::reset();
    rtt::logged_executive<rt::deep_parent> exec;
    exec.start();
    exec.tick(0.0);
    CHECK(rtt::events == strings{
                             "start deep_parent [deep_parent_1]",
                             "start mid [deep_mid_1]",
                             "start leaf [deep_leaf_1]",
                             "update deep_leaf",
                             "update deep_mid",
                             "start other [deep_other_1]",  // its C++ precondition: mid.running()
                             "update deep_other",
                             "update deep_parent",
                         });
    rtt::events.clear();
    exec.tick(0.1);
    CHECK(rtt::events == strings{"update deep_leaf", "update deep_mid", "update deep_other", "update deep_parent"});
}

TEST_CASE("a condition's child status reads the same flag as the child's status (child_is and child())") {
    rtt::reset();
    rtt::logged_executive<rt::deep_parent> exec;
    exec.start();
    exec.tick(0.0);
    using I = rt::deep_parent_1_declaration;
    using Q = borg::expr::child_query;
    auto& root = const_cast<borg::behavior_instance<rt::deep_parent>&>(exec.root());
    const auto agree = [&] {
        const borg::detail::implementation_state<I>* st = root.state_of<I>();
        REQUIRE(st != nullptr);
        const borg::detail::instance_environment<typename decltype(exec)::memory_type, rt::deep_parent, I> env{
            {exec.memory()}, root.params(), *st};
        const borg::child_state mid = env.child<"mid">();
        CHECK(env.child_is<"mid", Q::finished>() == mid.finished);
        CHECK(env.child_is<"mid", Q::failed>() == mid.failed);
        CHECK(env.child_is<"mid", Q::running>() == mid.running);
        return mid;
    };
    CHECK(agree().running);
    rtt::ctl.stop_child = "mid";
    exec.tick(0.1);
    const borg::child_state stopped = agree();
    CHECK_FALSE(stopped.running);
    CHECK_FALSE(stopped.finished);
}

TEST_CASE("a finished child does not start again by itself") {
    rtt::reset();
    rtt::logged_executive<rt::once_parent> exec;
    auto& m = exec.memory();
    exec.start();
    exec.tick(0.0);
    REQUIRE(exec.find("once_parent/once")->status == borg::status::running);
    m.write<rt::keys::once_done>(true, 1.0);
    exec.tick(1.0);
    CHECK(exec.find("once_parent/once")->status == borg::status::finished);

    // its precondition (True) still holds and its postcondition no longer does
    m.write<rt::keys::once_done>(false, 2.0);
    for (double t = 2.0; t < 10.0; t += 1.0) exec.tick(t);
    CHECK(exec.find("once_parent/once")->status == borg::status::finished);
    CHECK(rtt::lines_starting("start once [").size() == 1);
    CHECK(rtt::count("update once_a") == 1);  // the tick it started; not after it finished
}

TEST_CASE("restart: ctx.restart(name) and ctx.child<name>().restart() start the child again") {
    rtt::reset();
    rtt::logged_executive<rt::once_parent> exec;
    auto& m = exec.memory();
    exec.start();
    exec.tick(0.0);
    m.write<rt::keys::once_done>(true, 1.0);
    exec.tick(1.0);
    REQUIRE(exec.find("once_parent/once")->status == borg::status::finished);
    m.write<rt::keys::once_done>(false, 2.0);

    rtt::ctl.restart_by_name = true;
    exec.tick(2.0);  // the parent's update restarts it: idle, after its own tick
    CHECK(exec.find("once_parent/once")->status == borg::status::idle);
    CHECK_FALSE(rtt::ctl.restart_unknown_result);  // ctx.restart("nobody") finds no child
    exec.tick(3.0);
    CHECK(exec.find("once_parent/once")->status == borg::status::running);
    CHECK(exec.find("once_parent/once")->implementation == "once_b");  // round_robin: the next one
    CHECK(rtt::lines_starting("start once [") == strings{"start once [once_a]", "start once [once_b]"});

    // the handle's restart() of a running child: stopped first, then idle, then started again
    rtt::ctl.restart_by_handle = true;
    exec.tick(4.0);
    CHECK(rtt::count("stop once (restarted)") == 1);
    CHECK(exec.find("once_parent/once")->status == borg::status::idle);
    exec.tick(5.0);
    CHECK(exec.find("once_parent/once")->status == borg::status::running);
    CHECK(exec.find("once_parent/once")->implementation == "once_a");
    m.write<rt::keys::once_done>(true, 6.0);
    exec.tick(6.0);
    CHECK(exec.find("once_parent/once")->status == borg::status::finished);
    CHECK(rtt::lines_starting("start once [").size() == 3);
}

TEST_CASE("stopping an instance stops its running children first") {
    rtt::reset();
    rtt::logged_executive<rt::deep_parent> exec;
    exec.start();
    exec.tick(0.0);

    SUBCASE("the executive stops the root") {
        rtt::events.clear();
        exec.stop();
        CHECK(rtt::events == strings{
                                 "on_stop deep_leaf",
                                 "stop leaf (its parent stopped)",
                                 "on_stop deep_mid",
                                 "stop mid (its parent stopped)",
                                 "on_stop deep_other",
                                 "stop other (its parent stopped)",
                                 "on_stop deep_parent",
                                 "stop deep_parent (stopped by the executive)",
                             });
        CHECK(exec.status() == borg::status::stopped);
        rtt::events.clear();
        exec.tick(1.0);
        CHECK(rtt::events.empty());
    }
    SUBCASE("a parent stops one child: its grandchild first; it stays stopped") {
        rtt::ctl.stop_child = "mid";
        rtt::events.clear();
        exec.tick(1.0);
        CHECK(rtt::events == strings{
                                 "update deep_leaf",
                                 "update deep_mid",
                                 "update deep_other",
                                 "update deep_parent",
                                 "on_stop deep_leaf",
                                 "stop leaf (its parent stopped)",
                                 "on_stop deep_mid",
                                 "stop mid (stopped by its parent)",
                             });
        rtt::events.clear();
        exec.tick(2.0);
        CHECK(rtt::events == strings{"update deep_other", "update deep_parent"});
        CHECK(exec.find("deep_parent/mid")->status == borg::status::stopped);
        CHECK_FALSE(exec.find("deep_parent/mid")->failed);
        CHECK_FALSE(exec.find("deep_parent/mid/leaf"));  // a stopped instance has no children
    }
}

TEST_CASE("set_params on a child: its conditions see the new values at its next tick") {
    rtt::reset();
    rtt::logged_executive<rt::param_parent> exec;
    auto& m = exec.memory();
    m.write<rt::keys::level>(5, 0.0);
    exec.start();
    exec.tick(0.0);
    CHECK(rtt::ctl.target_seen == 10);
    CHECK(exec.find("param_parent/reach")->status == borg::status::running);  // 5 >= 10 is false

    rtt::ctl.new_target = 2;
    exec.tick(0.1);  // the child ticks before its parent's update sets the parameters
    CHECK(rtt::ctl.target_seen == 2);
    CHECK(exec.find("param_parent/reach")->status == borg::status::running);
    exec.tick(0.2);
    CHECK(exec.find("param_parent/reach")->status == borg::status::finished);  // 5 >= 2

    SUBCASE("ctx.set_params<name>(...) does the same") {
        rtt::logged_executive<rt::param_parent> other;
        other.memory().write<rt::keys::level>(5, 0.0);
        other.start();
        other.tick(0.0);
        rtt::ctl.new_target_by_name = 4;
        other.tick(0.1);
        CHECK(rtt::ctl.target_seen == 4);
        CHECK(other.find("param_parent/reach")->status == borg::status::running);
        other.tick(0.2);
        CHECK(other.find("param_parent/reach")->status == borg::status::finished);
    }
}

TEST_CASE("two children of the same behavior with different parameters") {
    rtt::reset();
    rtt::logged_executive<rt::pair_parent> exec;
    auto& m = exec.memory();
    exec.start();
    exec.tick(0.0);
    CHECK(rtt::ctl.low_target == 3);
    CHECK(rtt::ctl.high_target == 8);
    CHECK(rtt::ctl.low_status == borg::status::running);
    CHECK(rtt::ctl.high_status == borg::status::running);

    m.write<rt::keys::level>(5, 1.0);
    exec.tick(1.0);
    CHECK(rtt::ctl.low_status == borg::status::finished);  // 5 >= 3
    CHECK(rtt::ctl.high_status == borg::status::running);  // 5 >= 8 is false

    m.write<rt::keys::level>(9, 2.0);
    exec.tick(2.0);
    CHECK(rtt::ctl.high_status == borg::status::finished);
    CHECK(exec.find("pair_parent/low")->behavior == "reach");
    CHECK(exec.find("pair_parent/high")->behavior == "reach");
    CHECK(exec.find("pair_parent/low")->id != exec.find("pair_parent/high")->id);
}

TEST_CASE("finished_behaviors, running_behaviors, failed_behaviors, get_all_exceptions_behaviors, set_failed") {
    rtt::reset();
    rtt::logged_executive<rt::report_parent> exec;
    auto& m = exec.memory();
    exec.start();
    exec.tick(0.0);
    CHECK(rtt::ctl.finished.empty());
    CHECK(rtt::ctl.running == strings{"fin", "run", "exc", "late", "self_fail"});
    CHECK(rtt::ctl.failed == strings{"self_fail"});  // set_failed in its first update

    m.write<rt::keys::rep_done>(true, 2.0);
    m.write<rt::keys::boom>(true, 2.0);
    exec.tick(2.0);  // fin finishes, exc stops on its exception, late times out
    CHECK(rtt::ctl.finished == strings{"fin"});
    CHECK(rtt::ctl.running == strings{"run", "late", "self_fail"});
    CHECK(rtt::ctl.failed == strings{"exc", "late", "self_fail"});
    CHECK(rtt::ctl.exceptions == std::vector<rtt::failed_entry>{
                                     {"exc", {"m.isnow(boom == true)"}},
                                     {"late", {"timeout"}},
                                     {"self_fail", {"gave up"}},
                                 });
    CHECK(rtt::count("failure self_fail (gave up)") == 1);  // set_failed every update, reported once
    CHECK(exec.status() == borg::status::running);
    CHECK_FALSE(exec.failed());

    SUBCASE("set_failed on the root: the failed flag with the reason; the caller decides") {
        rtt::logged_executive<rt::giving_up> root;
        root.start();
        root.tick(0.0);
        CHECK(root.failed());
        CHECK(root.status() == borg::status::running);
        REQUIRE(root.reasons().size() == 1);
        CHECK(root.reasons()[0].kind == borg::failure_reason::set_failed);
        CHECK(root.reasons()[0].text == "gave up");
    }
}

TEST_CASE("exec.find(path) and for_each_instance") {
    rtt::reset();
    rtt::logged_executive<rt::deep_parent> exec;
    CHECK_FALSE(exec.find("deep_parent/mid"));
    exec.start();

    struct row {
        std::string name, behavior, implementation;
        borg::status status;
        std::size_t depth;
        bool operator==(const row&) const = default;
    };
    auto rows = [&] {
        std::vector<row> out;
        exec.for_each_instance([&](const borg::instance_info& i) {
            out.push_back({std::string{i.name}, std::string{i.behavior}, std::string{i.implementation}, i.status,
                           i.depth});
        });
        return out;
    };
    // started, not ticked: the root runs, its children are there, idle
    CHECK(rows() == std::vector<row>{
                        {"deep_parent", "deep_parent", "deep_parent_1", borg::status::running, 0},
                        {"mid", "deep_mid", "", borg::status::idle, 1},
                        {"other", "deep_other", "", borg::status::idle, 1},
                    });
    exec.tick(0.0);
    CHECK(rows() == std::vector<row>{
                        {"deep_parent", "deep_parent", "deep_parent_1", borg::status::running, 0},
                        {"mid", "deep_mid", "deep_mid_1", borg::status::running, 1},
                        {"leaf", "deep_leaf", "deep_leaf_1", borg::status::running, 2},
                        {"other", "deep_other", "deep_other_1", borg::status::running, 1},
                    });

    const auto leaf = exec.find("deep_parent/mid/leaf");
    REQUIRE(leaf);
    CHECK(leaf->name == "leaf");
    CHECK(leaf->behavior == "deep_leaf");
    CHECK(leaf->implementation == "deep_leaf_1");
    CHECK(leaf->depth == 2);
    CHECK(leaf->status == borg::status::running);
    CHECK_FALSE(leaf->failed);
    CHECK(leaf->reasons.empty());
    static_assert(std::is_same_v<decltype(borg::instance_info::reasons), borg::failure_view>);
    static_assert(std::is_same_v<decltype(borg::failed_child::reasons), borg::failure_view>);
    static_assert(std::is_same_v<decltype(borg::instance_info::status), borg::status>);
    CHECK(exec.find("deep_parent")->depth == 0);
    CHECK(exec.find("deep_parent/other")->behavior == "deep_other");
    for (std::string_view missing : {"", "deep_parent/leaf", "mid/leaf", "deep_parent/mid/leaf/x", "deep_parent/mi",
                                     "deep_parent/mid/", "deep_parent//mid", "deep_parent/other/leaf", "deep_paren", "other"}) {
        CAPTURE(missing);
        CHECK_FALSE(exec.find(missing));
    }
    std::vector<std::uint32_t> ids;
    exec.for_each_instance([&](const borg::instance_info& i) { ids.push_back(i.id); });
    REQUIRE(ids.size() == 4);
    for (std::size_t a = 0; a != ids.size(); ++a)
        for (std::size_t b = a + 1; b != ids.size(); ++b) CHECK(ids[a] != ids[b]);
}
