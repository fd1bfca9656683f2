// The C++ implementations of tests/runtime/behaviors.config, and what the
// runtime tests record: one log of implementation calls and observer
// events, in the order they happen, and a few switches the tests flip to
// make an implementation act in its next update().
#pragma once

#include "behaviors.hpp"

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <borg/condition.hpp>
#include <borg/context.hpp>
#include <borg/executive.hpp>
#include <borg/trace.hpp>

namespace rtt {

/// Everything that happened, in order: "update <behavior>", "on_stop <behavior>"
/// from the implementations, "<event> <instance> [<implementation>] (<detail>)"
/// from the observer.
inline std::vector<std::string> events;

inline void log(std::string line) { events.push_back(std::move(line)); }

/// The lines of `events` that start with `prefix`, in order.
inline std::vector<std::string> lines_starting(std::string_view prefix) {
    std::vector<std::string> out;
    for (const auto& e : events)
        if (std::string_view{e}.substr(0, prefix.size()) == prefix) out.push_back(e);
    return out;
}

/// Where `line` is in `events` (events.size() if it is not).
inline std::size_t position(std::string_view line) {
    std::size_t i = 0;
    while (i != events.size() && events[i] != line) ++i;
    return i;
}

inline std::size_t count(std::string_view line) {
    std::size_t n = 0;
    for (const auto& e : events) n += e == line;
    return n;
}

/// One failed child as get_all_exceptions_behaviors() reported it.
struct failed_entry {
    std::string name;
    std::vector<std::string> reasons;
    friend bool operator==(const failed_entry&, const failed_entry&) = default;
};

/// What the tests ask of implementations, and what implementations saw.
struct control {
    // the spelling of child and set_params calls: `ctx.child(rt::children::<impl>::<name>)`
    // (or borg::child<"name">), or with .template, `ctx.template child<"name">()` (both must work alike)
    bool old_spelling = false;
    // exc_parent_1
    bool ask_stop = false;
    bool ask_keeper = false;
    bool by_name_keeper = false;
    bool by_name_nobody = true;
    // deep_parent_1
    std::string stop_child;
    // once_parent_1
    bool restart_by_name = false;
    bool restart_by_handle = false;
    bool restart_unknown_result = true;
    // param_parent_1
    std::optional<std::int64_t> new_target, new_target_by_name;
    std::int64_t target_seen = -1;
    // pair_parent_1
    std::int64_t low_target = -1, high_target = -1;
    borg::status low_status = borg::status::idle, high_status = borg::status::idle;
    // report_parent_1
    std::vector<std::string> finished, running, failed;
    std::vector<failed_entry> exceptions;
    // clocked_1
    std::vector<double> elapsed, now;
    // learn_parent_1
    bool restart_student = false;
    bool stop_student = false;
    // walk_and_grab_1
    std::vector<failed_entry> a2_exceptions;
    std::vector<std::string> a2_running;
};
inline control ctl;

/// A fresh log and fresh switches, for the start of a test.
inline void reset() {
    events.clear();
    ctl = control{};
}

/// Logs every event of the executive into `events`.
struct logging_observer {
    void on_event(const borg::trace_event& e) {
        std::string line{borg::to_string(e.kind)};
        line += ' ';
        line += e.name;
        if (e.kind == borg::trace_event::start) {
            line += " [";
            line += e.implementation;
            line += ']';
        }
        if (!e.detail.empty()) {
            line += " (";
            line += e.detail;
            line += ')';
        }
        log(std::move(line));
    }
};

template <class Root>
using logged_executive = borg::executive<Root, borg::no_body, logging_observer>;

template <class List>
std::vector<std::string> names(const List& list) {
    std::vector<std::string> out;
    for (const auto& n : list) out.emplace_back(n);
    return out;
}

template <class List>
std::vector<failed_entry> entries(const List& list) {
    std::vector<failed_entry> out;
    for (const auto& c : list) {
        failed_entry f{std::string{c.name}, {}};
        for (const auto& r : c.reasons) f.reasons.emplace_back(r.text);
        out.push_back(std::move(f));
    }
    return out;
}

/// An implementation that logs its update() and on_stop() under Tag.
template <borg::fixed_string Tag>
struct logged {
    template <class Ctx>
    void update(Ctx&) {
        log("update " + std::string{Tag.view()});
    }
    template <class Ctx>
    void on_stop(Ctx&) {
        log("on_stop " + std::string{Tag.view()});
    }
};

}  // namespace rtt

namespace rt {

// ---------------------------------------------------------------- the order of one tick
struct order_root_1 : rtt::logged<"order_root"> {};
struct order_leaf_a_1 : rtt::logged<"order_leaf_a"> {};
struct order_leaf_b_1 : rtt::logged<"order_leaf_b"> {};

// ---------------------------------------------------------------- timeout, exceptions
struct slow_1 : rtt::logged<"slow"> {};
struct fragile_1 : rtt::logged<"fragile"> {};

struct exc_parent_1 {
    template <class Ctx>
    void update(Ctx& ctx) {
        if (rtt::ctl.ask_stop) {
            if (rtt::ctl.old_spelling) ctx.template child<"asked">().stop_in_case_of_exception(true);
            else ctx.child(rt::children::exc_parent_1::asked).stop_in_case_of_exception(true);
            rtt::ctl.by_name_keeper = ctx.stop_in_case_of_exception("keeper", false);
            rtt::ctl.by_name_nobody = ctx.stop_in_case_of_exception("nobody", true);
            rtt::ctl.ask_stop = false;
        }
        if (rtt::ctl.ask_keeper) {
            rtt::ctl.ask_keeper = false;
            ctx.stop_in_case_of_exception("keeper", true);
        }
    }
};

// ---------------------------------------------------------------- children in declared order
struct seq_parent_1 : rtt::logged<"seq_parent"> {};
struct seq_z_1 : rtt::logged<"seq_z"> {};
struct seq_a_1 : rtt::logged<"seq_a"> {};
struct seq_m_1 : rtt::logged<"seq_m"> {};

// ---------------------------------------------------------------- children declared in C++
struct deep_parent_1 : rtt::logged<"deep_parent"> {
    static constexpr auto children =
        borg::children(borg::declare_child<rt::deep_mid>("mid", {}, borg::always),
                       borg::declare_child<rt::deep_other>("other", {},
                                                           borg::when("mid.running()", borg::child<"mid">.running())));
    template <class Ctx>
    void update(Ctx& ctx) {
        rtt::logged<"deep_parent">::update(ctx);
        if (!rtt::ctl.stop_child.empty()) {
            ctx.stop(rtt::ctl.stop_child);
            rtt::ctl.stop_child.clear();
        }
    }
};
struct deep_mid_1 : rtt::logged<"deep_mid"> {};
struct deep_leaf_1 : rtt::logged<"deep_leaf"> {};
struct deep_other_1 : rtt::logged<"deep_other"> {};

// ---------------------------------------------------------------- finished stays finished; restart
struct once_a : rtt::logged<"once_a"> {};
struct once_b : rtt::logged<"once_b"> {};
struct once_parent_1 {
    template <class Ctx>
    void update(Ctx& ctx) {
        if (rtt::ctl.restart_by_name) {
            rtt::ctl.restart_by_name = false;
            ctx.restart("once");
            rtt::ctl.restart_unknown_result = ctx.restart("nobody");
        }
        if (rtt::ctl.restart_by_handle) {
            rtt::ctl.restart_by_handle = false;
            if (rtt::ctl.old_spelling) ctx.template child<"once">().restart();
            else ctx.child(rt::children::once_parent_1::once).restart();
        }
    }
};
struct pick_a {};
struct pick_b {};

// ---------------------------------------------------------------- False never finishes
struct forever_1 : rtt::logged<"forever"> {};

// ---------------------------------------------------------------- parameters
struct reach_1 {};
struct param_parent_1 {
    template <class Ctx>
    void update(Ctx& ctx) {
        auto reach = rtt::ctl.old_spelling ? ctx.template child<"reach">() : ctx.child(rt::children::param_parent_1::reach);
        if (rtt::ctl.new_target) {
            reach.set_params({.target = *rtt::ctl.new_target});
            rtt::ctl.new_target.reset();
        }
        if (rtt::ctl.new_target_by_name) {
            if (rtt::ctl.old_spelling)
                ctx.template set_params<"reach">(rt::reach_params{.target = *rtt::ctl.new_target_by_name});
            else
                ctx.set_params(rt::children::param_parent_1::reach, {.target = *rtt::ctl.new_target_by_name});
            rtt::ctl.new_target_by_name.reset();
        }
        rtt::ctl.target_seen = reach.params().target;
    }
};
struct pair_parent_1 {
    template <class Ctx>
    void update(Ctx& ctx) {
        if (rtt::ctl.old_spelling) {
            rtt::ctl.low_target = ctx.template child<"low">().params().target;
            rtt::ctl.high_target = ctx.template child<"high">().params().target;
            rtt::ctl.low_status = ctx.template child<"low">().status();
            rtt::ctl.high_status = ctx.template child<"high">().status();
        } else {
            rtt::ctl.low_target = ctx.child(rt::children::pair_parent_1::low).params().target;
            rtt::ctl.high_target = ctx.child(borg::child<"high">).params().target;  // the same type as the constant
            rtt::ctl.low_status = ctx.child(rt::children::pair_parent_1::low).status();
            rtt::ctl.high_status = ctx.child(rt::children::pair_parent_1::high).status();
        }
    }
};

// ---------------------------------------------------------------- what the context reports
struct quick_1 {};
struct giving_up_1 {
    template <class Ctx>
    void update(Ctx& ctx) {
        ctx.set_failed("gave up");
    }
};
struct report_parent_1 {
    template <class Ctx>
    void update(Ctx& ctx) {
        rtt::ctl.finished = rtt::names(ctx.finished_behaviors());
        rtt::ctl.running = rtt::names(ctx.running_behaviors());
        rtt::ctl.failed = rtt::names(ctx.failed_behaviors());
        rtt::ctl.exceptions = rtt::entries(ctx.get_all_exceptions_behaviors());
    }
};

// ---------------------------------------------------------------- memory queries
struct fresh_wait_1 {};
struct latch_wait_1 {};
struct unknown_wait_1 {};
struct speed_wait_1 {};

// ---------------------------------------------------------------- time
struct clocked_1 {
    template <class Ctx>
    void update(Ctx& ctx) {
        rtt::ctl.elapsed.push_back(ctx.elapsed());
        rtt::ctl.now.push_back(ctx.now());
    }
};

// ---------------------------------------------------------------- selector feedback
struct learner_1 {};
struct learn_parent_1 {
    template <class Ctx>
    void update(Ctx& ctx) {
        if (rtt::ctl.restart_student) {
            rtt::ctl.restart_student = false;
            ctx.restart("student");
        }
        if (rtt::ctl.stop_student) {
            rtt::ctl.stop_student = false;
            ctx.stop("student");
        }
    }
};

// ---------------------------------------------------------------- shared storage
struct big_a {
    std::array<std::byte, 4096> scratch{};
    std::uint64_t updates = 0;
    template <class Ctx>
    void update(Ctx&) {
        scratch[updates++ % scratch.size()] = std::byte{0xa};
    }
};
struct big_b {
    std::array<double, 512> samples{};
    std::uint64_t updates = 0;
    template <class Ctx>
    void update(Ctx& ctx) {
        samples[updates++ % samples.size()] = ctx.now();
    }
};

// ---------------------------------------------------------------- implementation lifetimes
/// Counts the implementation objects alive: built at each start, destroyed at each end.
struct life_counter {
    static inline int alive = 0;
    static inline int built = 0;
    int serial = ++built;
    life_counter() noexcept { ++alive; }
    ~life_counter() { --alive; }
    life_counter(const life_counter&) = delete;
    life_counter& operator=(const life_counter&) = delete;
};
struct life_a : life_counter {};
struct life_b : life_counter {};
struct lifetime_parent_1 : life_counter {};

// ---------------------------------------------------------------- the architecture's example A.2
struct goto_location_direct : rtt::logged<"goto_location_direct"> {};
struct goto_location_waypoints : rtt::logged<"goto_location_waypoints"> {};
struct grab_object_1 : rtt::logged<"grab_object"> {};
struct approach_object_1 : rtt::logged<"approach_object"> {};
struct close_gripper_1 : rtt::logged<"close_gripper"> {};
struct walk_and_grab_1 {
    template <class Ctx>
    void update(Ctx& ctx) {
        rtt::ctl.a2_exceptions = rtt::entries(ctx.get_all_exceptions_behaviors());
        rtt::ctl.a2_running = rtt::names(ctx.running_behaviors());
    }
};

}  // namespace rt
