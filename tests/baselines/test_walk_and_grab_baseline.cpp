// borg-bench's same-semantics baseline of walk_and_grab
// (benchmarks/baselines/walk_and_grab.hpp) is borg's semantics: borg's
// executive and the baseline are given the same perception, the same
// start/stop calls and the same tick times, and after every tick each
// instance's status and failed flag must be the same. Scripted sequences
// first (the task done, each failure, freshness at its bound, time going
// back), then random ones: random values, write times, stale and future
// stamps, keys never written, NaN values, long enough for every timeout.
#include "behaviors.hpp"  // config/behaviors.config, namespace robot
#include "baselines/walk_and_grab.hpp"

#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <string_view>

#include <doctest/doctest.h>

#include <borg/executive.hpp>

// The implementations: no update code (the baseline's no_user_code).
struct robot::goto_location_direct {};
struct robot::goto_location_waypoints {};
struct robot::grab_object_1 {};
struct robot::approach_object_1 {};
struct robot::close_gripper_1 {};
struct robot::walk_and_grab_1 {};
struct robot::follow_me_1 {};

namespace {

namespace bl = borg_baselines;
using baseline = bl::walk_and_grab_same_semantics<>;

struct path_of {
    std::string_view path;
    bl::instance which;
    bl::instance parent;
};
constexpr std::array<path_of, bl::instance_count> paths{{
    {"walk_and_grab", bl::instance::walk_and_grab, bl::instance::walk_and_grab},
    {"walk_and_grab/grab", bl::instance::grab, bl::instance::walk_and_grab},
    {"walk_and_grab/grab/approach", bl::instance::approach, bl::instance::grab},
    {"walk_and_grab/grab/closegripper", bl::instance::closegripper, bl::instance::grab},
    {"walk_and_grab/walk_to_kitchen", bl::instance::walk_to_kitchen, bl::instance::walk_and_grab},
}};

bl::status baseline_status(borg::status s) {
    switch (s) {
        case borg::status::idle: return bl::status::idle;
        case borg::status::running: return bl::status::running;
        case borg::status::finished: return bl::status::finished;
        case borg::status::stopped: return bl::status::stopped;
    }
    return bl::status::idle;
}
const char* name_of(bl::status s) {
    switch (s) {
        case bl::status::idle: return "idle";
        case bl::status::running: return "running";
        case bl::status::finished: return "finished";
        case bl::status::stopped: return "stopped";
    }
    return "?";
}
bl::location baseline_location(robot::location l) {
    switch (l) {
        case robot::location::kitchen: return bl::location::kitchen;
        case robot::location::living_room: return bl::location::living_room;
        case robot::location::hallway: return bl::location::hallway;
    }
    return bl::location::hallway;
}

/// What happened across the sequences, so that the random ones are known to
/// reach every outcome the graph has.
struct coverage {
    std::array<std::array<std::uint64_t, 4>, bl::instance_count> status{};  // ticks ending in each status
    std::array<std::uint64_t, bl::instance_count> failed{};                 // ticks ending with the flag set
    std::uint64_t compared = 0;                                            // instances compared
};

/// Every instance's status and failed flag as borg's trace events tell
/// them, including the children of an instance that ended (which
/// exec.find() no longer sees: borg frees them).
struct event_statuses {
    std::array<bl::status, bl::instance_count> status{};
    std::array<bool, bl::instance_count> failed{};
};
struct status_observer {
    event_statuses* out = nullptr;
    void on_event(const borg::trace_event& e) noexcept {
        std::size_t i = 0;
        while (i != paths.size() && paths[i].path.substr(paths[i].path.rfind('/') + 1) != e.name) ++i;
        if (i == paths.size()) return;  // the executive's own events
        switch (e.kind) {
            case borg::trace_event::start:
                out->status[i] = bl::status::running;
                out->failed[i] = false;
                for (std::size_t c = 0; c != paths.size(); ++c)  // a new run: its children are new
                    if (c != i && paths[c].path.starts_with(paths[i].path)) {
                        out->status[c] = bl::status::idle;
                        out->failed[c] = false;
                    }
                break;
            case borg::trace_event::finish: out->status[i] = bl::status::finished; break;
            case borg::trace_event::stop: out->status[i] = bl::status::stopped; break;
            case borg::trace_event::failure:
            case borg::trace_event::exception: out->failed[i] = true; break;
            default: break;
        }
    }
};
using executive = borg::executive<robot::walk_and_grab, borg::no_body, status_observer>;

/// borg's executive and the baseline side by side.
struct pair_of_graphs {
    borg::no_body body;
    event_statuses events;
    executive exec{body, status_observer{&events}};
    baseline base;
    coverage* cov = nullptr;
    std::string where;  // what the sequence is, for a failure's message

    void write_cup_holding(bool v, double t) {
        exec.memory().write(robot::mem::cup_holding, v, t);
        base.write_cup_holding(v, t);
    }
    void write_cup_visible(bool v, double t) {
        exec.memory().write(robot::mem::cup_visible, v, t);
        base.write_cup_visible(v, t);
    }
    void write_cup_distance(double v, double t) {
        exec.memory().write(robot::mem::cup_distance, v, t);
        base.write_cup_distance(v, t);
    }
    void write_emptytable(bool v, double t) {
        exec.memory().write(robot::mem::emptytable, v, t);
        base.write_emptytable(v, t);
    }
    void write_locations(robot::location v, double t) {
        exec.memory().write(robot::mem::locations, v, t);
        base.write_locations(baseline_location(v), t);
    }
    void write_robot_battery(double v, double t) {
        exec.memory().write(robot::mem::robot_battery, v, t);
        base.write_robot_battery(v, t);
    }
    void write_robot_stalled(bool v, double t) {
        exec.memory().write(robot::mem::robot_stalled, v, t);
        base.write_robot_stalled(v, t);
    }
    void write_person_visible(bool v, double t) {
        exec.memory().write(robot::mem::person_visible, v, t);
        base.write_person_visible(v, t);
    }
    void start() {
        exec.start({});
        base.start();
    }
    void stop() {
        exec.stop();
        base.stop();
    }

    /// Ticks both at `now` and compares every instance; false (and a failed
    /// check saying where) at the first difference.
    bool tick(double now, std::uint64_t k) {
        exec.tick(now);
        base.tick(now);
        for (const path_of& p : paths) {
            const auto info = exec.find(p.path);
            const bl::status bs = base.status_of(p.which);
            const bool bf = base.failed(p.which);
            std::ostringstream what;
            if (info) {
                const bl::status es = baseline_status(info->status);
                const std::size_t i = static_cast<std::size_t>(p.which);
                if (es == bs && info->failed == bf && events.status[i] == es && events.failed[i] == bf) {
                    if (cov != nullptr) {
                        ++cov->compared;
                        ++cov->status[static_cast<std::size_t>(p.which)][static_cast<std::size_t>(bs)];
                        cov->failed[static_cast<std::size_t>(p.which)] += bf ? 1 : 0;
                    }
                    continue;
                }
                what << "borg " << name_of(es) << (info->failed ? " failed" : "") << " (by its events "
                     << name_of(events.status[i]) << (events.failed[i] ? " failed" : "") << "), baseline "
                     << name_of(bs) << (bf ? " failed" : "");
            } else {
                // borg keeps the children of a running instance only: the parent must not run, and the
                // status is the one borg's events gave it last
                const std::size_t i = static_cast<std::size_t>(p.which);
                if (base.status_of(p.parent) != bl::status::running && events.status[i] == bs &&
                    events.failed[i] == bf) {
                    if (cov != nullptr) {
                        ++cov->compared;
                        ++cov->status[i][static_cast<std::size_t>(bs)];
                        cov->failed[i] += bf ? 1 : 0;
                    }
                    continue;
                }
                what << "borg no longer has the instance (its parent does not run; by its events "
                     << name_of(events.status[i]) << (events.failed[i] ? " failed" : "") << "), the baseline: parent "
                     << name_of(base.status_of(p.parent)) << ", " << name_of(bs) << (bf ? " failed" : "");
            }
            std::ostringstream when;
            when << where << ", tick " << k << " at t = " << now << " (" << std::hexfloat << now << ")";
            FAIL_CHECK(when.str() << ": " << p.path << ": " << what.str());
            return false;
        }
        return true;
    }
};

constexpr robot::location kitchen = robot::location::kitchen;
constexpr robot::location hallway = robot::location::hallway;

}  // namespace

TEST_CASE("same semantics: the task done, step by step") {
    pair_of_graphs g;
    g.where = "the task";
    g.start();
    std::uint64_t k = 0;
    double t = 0;
    // the cup seen far, then closer, then between the paddles; held; the kitchen reached
    for (; t < 3.0; t += 0.1) {
        g.write_cup_visible(true, t);
        g.write_cup_distance(0.5 - t * 0.16, t);
        g.write_robot_battery(12.4, t);
        g.write_locations(hallway, t);
        REQUIRE(g.tick(t, k++));
    }
    CHECK(g.base.status_of(bl::instance::approach) == bl::status::finished);
    CHECK(g.base.status_of(bl::instance::closegripper) == bl::status::running);
    for (int i = 0; i < 5; ++i, t += 0.1) {
        g.write_cup_holding(true, t);
        REQUIRE(g.tick(t, k++));
    }
    CHECK(g.base.status_of(bl::instance::grab) == bl::status::finished);
    CHECK(g.base.status_of(bl::instance::walk_to_kitchen) == bl::status::running);
    for (int i = 0; i < 50; ++i, t += 0.1) {
        if (i == 40) g.write_locations(kitchen, t);
        REQUIRE(g.tick(t, k++));
    }
    CHECK(g.base.status_of(bl::instance::walk_and_grab) == bl::status::finished);
    CHECK_FALSE(g.base.failed(bl::instance::walk_and_grab));
    CHECK(g.exec.status() == borg::status::finished);
}

TEST_CASE("same semantics: each failure") {
    SUBCASE("the table is empty: grab fails and stops, its children with it") {
        pair_of_graphs g;
        g.where = "empty table";
        g.start();
        double t = 0;
        std::uint64_t k = 0;
        for (; k < 20; ++k, t += 0.1) {
            g.write_cup_visible(true, t);
            g.write_cup_distance(0.4, t);
            if (k == 10) g.write_emptytable(true, t);
            REQUIRE(g.tick(t, k));
        }
        CHECK(g.base.status_of(bl::instance::grab) == bl::status::stopped);
        CHECK(g.base.failed(bl::instance::grab));
        CHECK(g.base.status_of(bl::instance::approach) == bl::status::stopped);
    }
    SUBCASE("the battery runs low: walk_and_grab fails and runs on") {
        pair_of_graphs g;
        g.where = "battery";
        g.start();
        double t = 0;
        for (std::uint64_t k = 0; k < 100; ++k, t += 0.1) {
            g.write_robot_battery(12.0 - 0.02 * static_cast<double>(k), t);
            g.write_cup_visible(true, t);
            REQUIRE(g.tick(t, k));
        }
        CHECK(g.base.failed(bl::instance::walk_and_grab));
        CHECK(g.base.status_of(bl::instance::walk_and_grab) == bl::status::running);
    }
    SUBCASE("every timeout, and the robot stalled on the way") {
        pair_of_graphs g;
        g.where = "timeouts";
        g.start();
        double t = 0;
        std::uint64_t k = 0;
        // the approach never ends (20 s), then it does; closing never holds (5 s), then it does; grab took
        // over 30 s; the walk never arrives (60 s) and stalls once
        for (; t < 200.0; t += 0.05, ++k) {
            g.write_cup_visible(true, t);
            g.write_cup_distance(t < 25.0 ? 0.3 : 0.01, t);
            g.write_cup_holding(t > 32.0, t);
            g.write_robot_stalled(t > 100.0 && t < 100.2, t);
            g.write_locations(hallway, t);
            REQUIRE(g.tick(t, k));
        }
        for (bl::instance i : {bl::instance::approach, bl::instance::closegripper, bl::instance::grab,
                               bl::instance::walk_to_kitchen})
            CHECK(g.base.failed(i));
        CHECK(g.base.status_of(bl::instance::walk_to_kitchen) == bl::status::running);
    }
}

TEST_CASE("same semantics: freshness at its bound, keys never written, time going back") {
    SUBCASE("a fact is fresh up to exactly its freshness after the write, in double arithmetic") {
        // cup.visible (0.5 s) written once at w; ticks at the doubles around w + 0.5
        for (double w : {0.0, 0.1, 0.3, 0.7, 1.0 / 3.0, 12.345678, 1.0e6 + 0.1, 3.0e9}) {
            pair_of_graphs g;
            g.where = "visible written at " + std::to_string(w);
            g.start();
            g.write_cup_visible(true, w);
            g.write_cup_distance(0.4, w);
            double x = w + 0.5;
            for (int i = 0; i < 3; ++i) x = std::nextafter(x, -1.0);
            std::uint64_t k = 0;
            REQUIRE(g.tick(w, k++));  // grab and approach start
            for (int i = 0; i < 7; ++i, x = std::nextafter(x, 1e300)) {
                g.write_robot_stalled(false, x);  // keeps the tick from skipping nothing: a write elsewhere
                REQUIRE(g.tick(x, k++));
            }
            // then without writes, the bound passing between two ticks
            pair_of_graphs h;
            h.where = "no writes, visible written at " + std::to_string(w);
            h.start();
            h.write_cup_visible(true, w);
            k = 0;
            REQUIRE(h.tick(w, k++));
            x = w + 0.5;
            for (int i = 0; i < 3; ++i) x = std::nextafter(x, -1.0);
            for (int i = 0; i < 7; ++i, x = std::nextafter(x, 1e300)) REQUIRE(h.tick(x, k++));
        }
    }
    SUBCASE("the timeout at its bound: now - start > timeout") {
        for (double s : {0.0, 0.05, 2.5, 1.0 / 7.0, 1000.01}) {
            pair_of_graphs g;
            g.where = "approach started at " + std::to_string(s);
            g.start();
            std::uint64_t k = 0;
            REQUIRE(g.tick(s / 2, k++));
            g.write_cup_visible(true, s);
            g.write_cup_distance(0.4, s);
            REQUIRE(g.tick(s, k++));  // grab and approach start at s
            double x = s + 20.0;
            for (int i = 0; i < 3; ++i) x = std::nextafter(x, -1.0);
            for (int i = 0; i < 7; ++i, x = std::nextafter(x, 1e300)) {
                g.write_cup_visible(true, x);
                g.write_cup_distance(0.4, x);
                REQUIRE(g.tick(x, k++));
            }
            CHECK(g.base.failed(bl::instance::approach));
        }
    }
    SUBCASE("keys never written, ticks at NaN and back in time, start and stop") {
        pair_of_graphs g;
        g.where = "time";
        g.start();
        std::uint64_t k = 0;
        REQUIRE(g.tick(std::numeric_limits<double>::quiet_NaN(), k++));  // no time yet: skipped
        g.write_cup_visible(true, 1.0);
        REQUIRE(g.tick(1.0, k++));
        REQUIRE(g.tick(0.5, k++));  // back in time: no time passes
        REQUIRE(g.tick(std::numeric_limits<double>::quiet_NaN(), k++));
        REQUIRE(g.tick(1.4, k++));
        REQUIRE(g.tick(1.6, k++));  // cup.visible stale; approach keeps running
        g.write_cup_distance(std::numeric_limits<double>::quiet_NaN(), 1.6);  // refused
        g.write_cup_distance(0.01, 1.5);
        REQUIRE(g.tick(1.7, k++));  // approach finishes; closegripper starts
        g.stop();
        REQUIRE(g.tick(1.8, k++));
        g.start();
        REQUIRE(g.tick(1.9, k++));  // cup.visible is stale: grab does not start
        g.write_cup_visible(true, 1.9);
        REQUIRE(g.tick(1.9, k++));
        g.start();  // a restart while running
        REQUIRE(g.tick(2.0, k++));
        g.write_person_visible(true, 2.0);
        REQUIRE(g.tick(2.1, k++));
    }
    SUBCASE("the benchmark's own perception, 20000 ticks") {
        pair_of_graphs g;
        g.where = "benchmark";
        g.start();
        double t = 0;
        for (std::uint64_t i = 0; i < 20000; ++i, t += 0.01) {
            if (i % 4 == 0) {
                g.write_cup_visible(true, t);
                g.write_cup_distance(0.5 + static_cast<double>(i % 8) * 0.01, t);
                g.write_cup_holding(false, t);
                g.write_emptytable(false, t);
                g.write_robot_battery(12.6 - static_cast<double>(i % 1000) * 1e-4, t);
                g.write_robot_stalled((i % 97) == 0, t);
            }
            REQUIRE(g.tick(t, i));
        }
        CHECK(g.base.status_of(bl::instance::approach) == bl::status::running);
        CHECK(g.base.failed(bl::instance::approach));  // timed out after 20 s
    }
}

namespace {

/// One random sequence: how often each key is written and with what values
/// is drawn for the sequence (so that some keep a task going, some stop it,
/// some are never written), then every tick's writes and time.
void random_sequence(std::uint64_t seed, coverage& cov) {
    std::mt19937_64 rng(seed);
    const auto uniform = [&](double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng); };
    const auto chance = [&](double p) { return uniform(0, 1) < p; };
    const auto pick = [&](std::initializer_list<double> v) {
        return *(v.begin() + std::uniform_int_distribution<std::size_t>(0, v.size() - 1)(rng));
    };

    // per key: the probability of a write at a tick, of a true value (or a close/low one)
    constexpr int keys = 8;
    std::array<double, keys> write_p{}, true_p{};
    for (int key = 0; key < keys; ++key) {
        write_p[static_cast<std::size_t>(key)] = pick({0.0, 0.01, 0.05, 0.3, 0.7, 1.0});
        true_p[static_cast<std::size_t>(key)] = pick({0.0, 0.02, 0.1, 0.5, 0.9, 1.0});
    }
    const double stale_p = pick({0.0, 0.05, 0.3});  // a write stamped in the past (or the future)
    const double dt = pick({0.01, 0.05, 0.1, 0.3});
    const int ticks = 150.0 / dt > 4000 ? 4000 : static_cast<int>(150.0 / dt);

    pair_of_graphs g;
    g.cov = &cov;
    g.where = "random sequence " + std::to_string(seed);
    g.start();
    double t = pick({0.0, 0.0, 5.0, 1.0e5 + 0.3});
    const auto stamp = [&] {
        if (!chance(stale_p)) return t;
        const double r = uniform(0, 1);
        if (r < 0.1) return t + uniform(0, 0.5);                 // the future
        if (r < 0.3) return t - pick({0.3, 0.5, 5.0});            // a freshness away
        return t - uniform(0, 6.0);
    };
    for (int k = 0; k < ticks; ++k) {
        for (int key = 0; key < keys; ++key) {
            if (!chance(write_p[static_cast<std::size_t>(key)])) continue;
            const bool yes = chance(true_p[static_cast<std::size_t>(key)]);
            const double at = stamp();
            switch (key) {
                case 0: g.write_cup_holding(yes, at); break;
                case 1: g.write_cup_visible(yes, at); break;
                case 2: {
                    double d = yes ? pick({0.0, 0.05, uniform(-0.1, 0.05)}) : uniform(0.05, 1.0);
                    if (chance(0.01)) d = std::numeric_limits<double>::quiet_NaN();
                    g.write_cup_distance(d, at);
                    break;
                }
                case 3: g.write_emptytable(yes, at); break;
                case 4:
                    g.write_locations(yes ? robot::location::kitchen
                                          : (chance(0.5) ? robot::location::hallway : robot::location::living_room),
                                      at);
                    break;
                case 5: {
                    double v = yes ? pick({11.0 - 1e-9, uniform(9.0, 11.0)}) : pick({11.0, uniform(11.0, 12.6)});
                    if (chance(0.01)) v = std::numeric_limits<double>::quiet_NaN();
                    g.write_robot_battery(v, at);
                    break;
                }
                case 6: g.write_robot_stalled(yes, at); break;
                case 7: g.write_person_visible(yes, at); break;
                default: break;
            }
        }
        if (chance(0.002)) g.stop();
        if (chance(0.003) || (g.base.status_of(bl::instance::walk_and_grab) != bl::status::running && chance(0.01)))
            g.start();
        if (chance(0.002) && !g.tick(std::numeric_limits<double>::quiet_NaN(), static_cast<std::uint64_t>(k))) return;
        if (!g.tick(t, static_cast<std::uint64_t>(k))) return;
        const double r = uniform(0, 1);
        if (r < 0.005) t -= uniform(0, 0.5);  // back in time
        else if (r < 0.01) continue;         // the same time again
        else t += r < 0.05 ? uniform(0, 2 * dt) : dt;
    }
}

}  // namespace

TEST_CASE("same semantics: random perception, 400 sequences") {
    coverage cov;
    for (std::uint64_t seed = 1; seed <= 400; ++seed) random_sequence(seed, cov);
    CHECK(cov.compared > 1'000'000);
    // every instance was seen in every status it can take, and failed
    using bl::instance;
    const auto seen = [&](instance i, bl::status s) {
        return cov.status[static_cast<std::size_t>(i)][static_cast<std::size_t>(s)];
    };
    for (instance i : {instance::walk_and_grab, instance::grab, instance::approach, instance::closegripper,
                       instance::walk_to_kitchen}) {
        CAPTURE(static_cast<int>(i));
        CHECK(seen(i, bl::status::running) > 0);
        CHECK(seen(i, bl::status::finished) > 0);
        CHECK(seen(i, bl::status::stopped) > 0);
        CHECK(cov.failed[static_cast<std::size_t>(i)] > 0);
    }
    CHECK(seen(instance::grab, bl::status::idle) > 0);
    CHECK(seen(instance::walk_to_kitchen, bl::status::idle) > 0);
}

TEST_CASE("last_within: now <= last_within(stamp, span) exactly when now - stamp <= span") {
    const double inf = std::numeric_limits<double>::infinity();
    std::mt19937_64 rng(7);
    const auto uniform = [&](double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng); };
    const auto within = [](double now, double stamp, double span) { return now - stamp <= span; };
    std::uint64_t checked = 0;
    for (double span : {0.3, 0.5, 5.0, 20.0, 1.0e6, 1.0e-300}) {
        for (int i = 0; i < 4000; ++i) {
            double stamp = 0;
            switch (i % 8) {
                case 0: stamp = uniform(0, 100); break;
                case 1: stamp = uniform(-100, 0); break;
                case 2: stamp = -span + uniform(-1e-12, 1e-12); break;  // the bound near 0, where doubles are dense
                case 3: stamp = -span; break;
                case 4: stamp = uniform(-1e-300, 1e-300); break;
                case 5: stamp = uniform(1e9, 1e15); break;
                case 6: stamp = static_cast<double>(i) * 0.01; break;
                default: stamp = std::ldexp(uniform(-1, 1), static_cast<int>(uniform(-1074, 1023))); break;
            }
            const double b = bl::last_within(stamp, span);
            REQUIRE(within(b, stamp, span));
            REQUIRE_FALSE(within(std::nextafter(b, inf), stamp, span));
            for (double now : {uniform(stamp - 1, stamp + 2 * span), std::nextafter(b, -inf), stamp + span}) {
                REQUIRE((now <= b) == within(now, stamp, span));
                ++checked;
            }
        }
    }
    CHECK(std::isnan(bl::last_within(std::numeric_limits<double>::quiet_NaN(), 0.5)));
    CHECK(bl::last_within(-inf, 0.5) == -inf);
    CHECK(bl::last_within(inf, 0.5) == std::numeric_limits<double>::max());
    for (double now : {0.0, -1e300, 1e300}) {
        CHECK((now <= bl::last_within(-inf, 0.5)) == within(now, -inf, 0.5));
        CHECK((now <= bl::last_within(inf, 0.5)) == within(now, inf, 0.5));
    }
    CHECK(checked == 6 * 4000 * 3);
}
