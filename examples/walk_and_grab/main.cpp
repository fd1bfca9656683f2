// The architecture's example A.2 on a simulated world: grab the cup (stop
// grabbing on an exception), then walk to the kitchen. The world is a few
// variables the implementations change and "perception" writes into memory
// at every tick of 100 ms of simulated time.
//
//   walk_and_grab [--empty-table] [--trace FILE] [--seed N] [--episodes N] [--stats FILE]
//
// Prints one line per start, finish, failure, exception and stop, then a
// summary. Exit status 0 when the cup reached the kitchen (in every episode).
// --episodes repeats the task on a fresh world with what the selectors
// learned carried over; --stats loads that from FILE first and saves it after.
#include "behaviors.hpp"

#include <borg/executive.hpp>
#include <borg/select/file_storage.hpp>

#include <cstdio>
#include <cstring>
#include <string>

#include <CLI/CLI.hpp>
#include <fmt/core.h>

namespace world {

/// What the robot changes and perception reports.
struct state {
    robot::location at = robot::location::hallway;
    bool cup_on_table = true;
    bool holding = false;
    bool table_emptied_by_someone_else = false;  // --empty-table: the cup disappears while grabbing
    double distance_to_cup = 1.0;                // meters
    int approach_updates = 0;
};

}  // namespace world

// ------------------------------------------------------------ implementations

// Drives straight there: three ticks.
struct robot::goto_location_direct {
    int ticks = 0;
    void update(auto& ctx) {
        if (++ticks >= 3) ctx.body().at = ctx.params().location;
    }
};

// Follows the walls: slower, six ticks.
struct robot::goto_location_waypoints {
    int ticks = 0;
    void update(auto& ctx) {
        if (++ticks >= 6) ctx.body().at = ctx.params().location;
    }
};

// Grabbing is its children: approach, then close the gripper (behaviors.config).
struct robot::grab_object_1 {};

// Drives up to the cup, 25 cm per tick.
struct robot::approach_object_1 {
    void update(auto& ctx) {
        auto& w = ctx.body();
        w.distance_to_cup = w.distance_to_cup > 0.25 ? w.distance_to_cup - 0.25 : 0.0;
        if (++w.approach_updates == 2 && w.table_emptied_by_someone_else) w.cup_on_table = false;
    }
};

struct robot::close_gripper_1 {
    void update(auto& ctx) {
        auto& w = ctx.body();
        if (w.cup_on_table && w.distance_to_cup == 0.0) {
            w.cup_on_table = false;
            w.holding = true;
        }
    }
};

// Its children come from behaviors.config; when grab fails it says why.
struct robot::walk_and_grab_1 {
    bool reported = false;
    void update(auto& ctx) {
        for (const borg::failed_child& f : ctx.get_all_exceptions_behaviors()) {
            if (reported) break;
            for (const borg::failure_reason& r : f.reasons) fmt::print("           walk_and_grab sees {} failed: {}\n", f.name, r.text);
            reported = true;
            ctx.set_failed("could not grab the cup");
        }
    }
};

struct robot::follow_me_1 {};

// ------------------------------------------------------------ the run

namespace {

/// Prints each event as it happens and keeps them for --trace.
struct printer {
    borg::trace_recorder<256>* recorder = nullptr;
    void on_event(const borg::trace_event& e) {
        if (recorder) recorder->on_event(e);
        switch (e.kind) {
            case borg::trace_event::start:
                fmt::print("t={:5.1f} s  start    {:<16} {} with {}\n", e.at, e.name, e.behavior, e.implementation);
                break;
            case borg::trace_event::finish: fmt::print("t={:5.1f} s  finish   {}\n", e.at, e.name); break;
            case borg::trace_event::stop: fmt::print("t={:5.1f} s  stop     {:<16} ({})\n", e.at, e.name, e.detail); break;
            default:
                fmt::print("t={:5.1f} s  {:<8} {:<16} {}\n", e.at, borg::to_string(e.kind), e.name, e.detail);
                break;
        }
    }
};

void perceive(auto& m, const world::state& w, borg::seconds t) {
    m.write(robot::mem::locations, w.at, t);
    m.write(robot::mem::cup_visible, w.cup_on_table || w.holding, t);
    m.write(robot::mem::cup_holding, w.holding, t);
    if (w.cup_on_table) m.write(robot::mem::cup_distance, w.distance_to_cup, t);
    m.write(robot::mem::emptytable, !w.cup_on_table && !w.holding, t);
    m.write(robot::mem::robot_battery, 12.6, t);
    m.write(robot::mem::robot_stalled, false, t);
}

}  // namespace

int main(int argc, char** argv) {
    CLI::App app{"walk_and_grab: grab the cup and bring it to the kitchen, on a simulated world"};
    bool empty_table = false;
    std::string trace_path;
    std::uint64_t seed = 1;
    int episodes = 1;
    std::string stats_path;
    app.add_flag("--empty-table", empty_table, "the cup disappears while the robot approaches it");
    app.add_option("--trace", trace_path, "write the run as Chrome trace JSON (open it in Perfetto)");
    app.add_option("--seed", seed, "seed of the implementation selectors");
    app.add_option("--episodes", episodes, "run the task this many times, learning as it goes")->check(CLI::Range(1, 100000));
    app.add_option("--stats", stats_path, "load the selectors' stats from this file first, save them after");
    CLI11_PARSE(app, argc, argv);

    world::state w;
    borg::trace_recorder<256> recorder;
    using executive = borg::executive<robot::walk_and_grab, world::state, printer>;
    static executive exec{w, printer{&recorder}, seed};
    fmt::print("walk_and_grab: {} behaviors, the whole graph is one object of {} bytes\n",
               executive::behaviors::size, sizeof(executive));
    if (!stats_path.empty()) fmt::print("{}\n", borg::load(exec, stats_path.c_str()).text());

    bool all_ok = true;
    for (int episode = 1; episode <= episodes; ++episode) {
        if (episodes > 1) fmt::print("\nepisode {}\n", episode);
        w = world::state{};
        w.table_emptied_by_someone_else = empty_table;
        exec.start({});
        const borg::seconds begin = exec.now();
        borg::seconds t = begin;
        const std::uint64_t ticks_before = exec.ticks();
        for (; t < begin + 60.0 && (exec.ticks() == ticks_before || exec.status() == borg::status::running); t += 0.1) {
            perceive(exec.memory(), w, t);
            exec.tick(t);
            if (exec.failed()) exec.stop();  // the caller of the root decides: here, a failure ends the run
        }
        const bool ok = exec.status() == borg::status::finished && w.at == robot::location::kitchen && w.holding;
        all_ok = all_ok && ok;
        fmt::print("\n{} after {} ticks ({:.1f} s simulated): the robot is in the {}, {} the cup\n",
                   ok ? "done" : "FAILED", exec.ticks() - ticks_before, exec.now() - begin, borg::enum_name(w.at),
                   w.holding ? "holding" : "without");
        for (const auto& r : exec.reasons()) fmt::print("  walk_and_grab failed: {}\n", r.text);
    }

    fmt::print("\nwhat the selectors learned (runs, successes, mean duration):\n");
    exec.for_each_selector([](std::string_view behavior, const auto& names, const auto& selector) {
        for (std::size_t i = 0; i != names.size(); ++i) {
            const auto& a = selector.stats(i);
            if (a.plays) fmt::print("  {:<16} {:<24} {:>4} {:>4} {:>7.2f} s\n", behavior, names[i], a.plays, a.successes, a.durations.mean);
        }
    });
    if (!stats_path.empty()) {
        if (!borg::save(exec, stats_path.c_str())) {
            fmt::print(stderr, "walk_and_grab: cannot save the stats to {}\n", stats_path);
            return 2;
        }
        fmt::print("stats saved to {}\n", stats_path);
    }
    if (!trace_path.empty()) {
        std::FILE* f = std::fopen(trace_path.c_str(), "w");
        if (!f || !recorder.write_chrome_trace(f)) {
            fmt::print(stderr, "walk_and_grab: cannot write {}: {}\n", trace_path, std::strerror(errno));
            if (f) std::fclose(f);
            return 2;
        }
        std::fclose(f);
        fmt::print("trace written to {}\n", trace_path);
    }
    return all_ok ? 0 : 1;
}
