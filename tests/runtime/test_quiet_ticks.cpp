// Quiet ticks (borg/executive.hpp): a tick in which nothing can change is
// skipped. Skipping must never be seen: on random runs an executive that
// skips and one that does not (skip_quiet_ticks(false)) report the same
// events, at the same times, and agree on every instance after every tick;
// a key going stale, a write, a timeout, a start or stop by the caller each
// end a quiet spell at the first tick they can change something in.
#include "quiet.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include <doctest/doctest.h>

#include <borg/executive.hpp>
#include <borg/trace.hpp>

namespace qt {
/// What the worker's next update does (set by the tests before each tick).
enum class action { nothing, write_a, write_x, fail, restart_late, new_params };
inline action next_action = action::nothing;
inline std::uint64_t updates = 0;

struct quiet_root_1 {};
struct wait_b_1 {};
struct wait_latch_1 {};
struct measure_1 {};
struct pick_first {};
struct pick_second {};
struct busy_root_1 {
    bool stop_after = true;
    template <class Ctx>
    void update(Ctx& ctx) {
        ++updates;
        if (next_action == action::restart_late) ctx.template child<"late">().restart();
        if (next_action == action::new_params) {  // after's exception stops it, or no longer does
            stop_after = !stop_after;
            if (stop_after) ctx.template child<"after">().stop_in_case_of_exception(true);
            else ctx.stop_in_case_of_exception("after", false);  // by run-time name
        }
    }
};
struct work_1 {
    template <class Ctx>
    void update(Ctx& ctx) {
        ++updates;
        switch (next_action) {
            case action::write_a: ctx.memory().write(mem::a, true, ctx.now()); break;
            case action::write_x: ctx.memory().write(mem::x, 2.5, ctx.now()); break;
            case action::fail: ctx.set_failed("tired"); break;
            default: break;
        }
    }
};
}  // namespace qt

namespace {

/// Every event as one line, and every instance after each tick.
struct lines {
    std::vector<std::string>* out;
    void on_event(const borg::trace_event& e) {
        out->push_back(std::string{borg::to_string(e.kind)} + " " + std::string{e.name} + " [" +
                       std::string{e.implementation} + "] at " + std::to_string(e.at) + " (" + std::string{e.detail} + ")");
    }
};
template <class Root>
using executive_of = borg::executive<Root, borg::no_body, lines>;
using executive = executive_of<qt::quiet_root>;
static_assert(executive::skips_quiet_ticks);
static_assert(!executive_of<qt::busy_root>::skips_quiet_ticks);

template <class Exec>
std::string snapshot(const Exec& exec) {
    std::string s;
    exec.for_each_instance([&](const borg::instance_info& i) {
        s += std::string{i.name} + ":" + std::string{borg::to_string(i.status)} + (i.failed ? "!" : "") + "/" +
             std::string{i.implementation} + "/" + std::to_string(i.reasons.size()) + " ";
    });
    return s;
}

std::uint64_t next_random(std::uint64_t& state) {  // splitmix64
    std::uint64_t z = (state += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
}

}  // namespace

/// Random runs of Root's graph, each twice side by side: with quiet ticks
/// and without. Returns the quiet ticks and all ticks.
template <class Root>
std::pair<std::uint64_t, std::uint64_t> compare_random_runs(std::uint64_t runs) {
    std::uint64_t quiet = 0, ticks = 0;
    for (std::uint64_t run = 0; run != runs; ++run) {
        std::vector<std::string> seen_skipping, seen_ticking;
        borg::no_body body_a, body_b;
        executive_of<Root> skipping{body_a, lines{&seen_skipping}, 7}, ticking{body_b, lines{&seen_ticking}, 7};
        ticking.skip_quiet_ticks(false);
        REQUIRE(skipping.skipping_quiet_ticks() == executive_of<Root>::skips_quiet_ticks);
        REQUIRE_FALSE(ticking.skipping_quiet_ticks());
        std::uint64_t state = run;
        double now = 0;
        skipping.start();
        ticking.start();
        for (int step = 0; step != 400; ++step) {
            const std::uint64_t r = next_random(state);
            // time: mostly small steps, sometimes a long wait, rarely backwards
            const double steps[] = {0.01, 0.05, 0.1, 0.2, 0.45, 1.1};
            now += (r % 50 == 0) ? -0.3 : steps[(r >> 8) % 6];
            // writes: none in most ticks, so that there are quiet spells
            if ((r >> 16) % 5 == 0) {
                const auto pick = (r >> 20) % 6;
                const bool flag = ((r >> 24) & 1) != 0;
                const double value = static_cast<double>((r >> 28) % 7) - 1.5;
                const double at = ((r >> 32) % 4 == 0) ? now - 0.2 : now;
                for (auto* m : {&skipping.memory(), &ticking.memory()}) {
                    switch (pick) {
                        case 0: m->write(qt::mem::a, flag, at); break;
                        case 1: m->write(qt::mem::b, flag, at); break;
                        case 2: m->write(qt::mem::x, value, at); break;
                        case 3: m->write(qt::mem::go, flag, at); break;
                        case 4: m->write(qt::mem::boom, (r >> 40) % 8 == 0, at); break;
                        default: m->write(qt::mem::done, (r >> 40) % 8 == 0, at); break;
                    }
                }
            }
            // the caller: a new run once the last has ended, sometimes a stop
            if (skipping.status() != borg::status::running && (r >> 44) % 3 == 0) {
                skipping.start();
                ticking.start();
            } else if ((r >> 44) % 97 == 0) {
                skipping.stop();
                ticking.stop();
            }
            // what the updates do in this tick (busy_root's graph): mostly nothing
            const auto a = (r >> 52) % 24;
            qt::next_action = a < 6 ? static_cast<qt::action>(a) : qt::action::nothing;
            qt::updates = 0;
            skipping.tick(now);
            const std::uint64_t updates_skipping = qt::updates;
            qt::updates = 0;
            ticking.tick(now);
            INFO("run " << run << ", step " << step << ", now " << now);
            REQUIRE(qt::updates == updates_skipping);
            REQUIRE(snapshot(skipping) == snapshot(ticking));
            REQUIRE(seen_skipping == seen_ticking);
        }
        CHECK(ticking.quiet_ticks() == 0);
        quiet += skipping.quiet_ticks();
        ticks += skipping.ticks();
    }
    qt::next_action = qt::action::nothing;
    return {quiet, ticks};
}

TEST_CASE("quiet ticks: skipping is never seen, on random runs") {
    const auto [quiet, ticks] = compare_random_runs<qt::quiet_root>(200);
    MESSAGE("skipped " << quiet << " of " << ticks << " ticks");
    CHECK(quiet > ticks / 10);  // the runs have quiet spells, and they were skipped
}

TEST_CASE("quiet ticks: a graph with updates ticks whole every time, whatever its updates do") {
    const auto [quiet, ticks] = compare_random_runs<qt::busy_root>(50);
    CHECK(quiet == 0);
    CHECK(ticks == 50 * 400);
}

TEST_CASE("quiet ticks: a key going stale ends a quiet spell at the first tick past its freshness") {
    std::vector<std::string> seen;
    borg::no_body body;
    executive exec{body, lines{&seen}};
    exec.memory().write(qt::mem::go, true, 0.0);
    exec.memory().write(qt::mem::a, true, 0.0);  // freshness 0.5: fresh while now <= 0.5
    exec.start();
    exec.tick(0.0);  // the root, watcher and picky start: not quiet
    REQUIRE(exec.find("quiet_root/watcher")->status == borg::status::running);
    REQUIRE(exec.find("quiet_root/lonely")->status == borg::status::idle);
    exec.tick(0.01);  // nothing happened in it: the next ticks are quiet
    const auto before = exec.quiet_ticks();
    for (double t = 0.02; t <= 0.35; t += 0.01) exec.tick(t);  // picky times out after 0.4
    CHECK(exec.quiet_ticks() > before);
    CHECK(exec.find("quiet_root/lonely")->status == borg::status::idle);
    // picky's timeout: 0.4 s after its start at 0, then the other implementation
    const auto first = std::string{exec.find("quiet_root/picky")->implementation};
    exec.tick(0.4);
    CHECK(exec.find("quiet_root/picky")->implementation == first);
    exec.tick(0.41);
    CHECK(exec.find("quiet_root/picky")->implementation != first);  // retried
    exec.tick(0.5);
    CHECK(exec.find("quiet_root/lonely")->status == borg::status::idle);  // a: 0.5 - 0 <= 0.5
    exec.tick(0.5000001);
    CHECK(exec.find("quiet_root/lonely")->status == borg::status::running);  // a is stale now
}

TEST_CASE("quiet ticks: a write, a timeout, a start and a stop each end a quiet spell") {
    std::vector<std::string> seen;
    borg::no_body body;
    executive exec{body, lines{&seen}};
    exec.start();
    exec.tick(0.0);
    exec.tick(0.1);
    exec.tick(0.2);
    CHECK(exec.quiet_ticks() == 2);  // nothing could start at 0 (no key written): 0.1 and 0.2 are quiet
    exec.memory().write(qt::mem::a, true, 0.2);
    exec.tick(0.3);  // the write: watcher starts
    CHECK(exec.find("quiet_root/watcher")->status == borg::status::running);
    const auto q = exec.quiet_ticks();
    exec.tick(0.4);
    exec.tick(0.5);
    CHECK(exec.quiet_ticks() == q + 1);
    // watcher times out 0.7 s after its start at 0.3: at the first tick past 1.0
    exec.tick(0.9);
    exec.tick(1.0);
    CHECK_FALSE(exec.find("quiet_root/watcher")->failed);
    exec.tick(1.0000001);
    CHECK(exec.find("quiet_root/watcher")->failed);
    exec.tick(1.1);  // after starts (watcher failed): a's stale, x never written
    CHECK(exec.find("quiet_root/after")->status == borg::status::running);
    exec.tick(1.2);
    exec.tick(1.3);
    const auto q2 = exec.quiet_ticks();
    CHECK(q2 > q + 1);
    exec.stop();  // the caller's stop: an event
    exec.tick(1.4);
    CHECK(exec.status() == borg::status::stopped);
    exec.start();
    exec.tick(1.5);  // the caller's start: not skipped
    CHECK(exec.find("quiet_root/lonely")->status == borg::status::idle);
    CHECK(exec.status() == borg::status::running);
    CHECK(exec.quiet_ticks() == q2);
}

TEST_CASE("quiet ticks: in a graph with updates, every tick runs the updates") {
    std::vector<std::string> seen;
    borg::no_body body;
    executive_of<qt::busy_root> exec{body, lines{&seen}};
    REQUIRE_FALSE(exec.skipping_quiet_ticks());
    exec.memory().write(qt::mem::go, true, 0.0);
    exec.start();
    qt::next_action = qt::action::nothing;
    qt::updates = 0;
    for (int i = 0; i != 10; ++i) exec.tick(0.1 * i);  // worker starts at 0
    CHECK(qt::updates == 2 * 10);  // worker's and the root's, in every tick
    CHECK(exec.quiet_ticks() == 0);
    // the worker writes a in its update: late (after it) starts in the same
    // tick, early (before it) in the next
    qt::next_action = qt::action::write_a;
    exec.tick(1.0);
    qt::next_action = qt::action::nothing;
    CHECK(exec.find("busy_root/late")->status == borg::status::running);
    CHECK(exec.find("busy_root/early")->status == borg::status::idle);
    exec.tick(1.1);
    CHECK(exec.find("busy_root/early")->status == borg::status::running);
}

TEST_CASE("memory::fresh_until: never after a fresh key goes stale, and just before it") {
    std::uint64_t state = 99;
    const auto uniform = [&state] { return static_cast<double>(next_random(state) >> 11) * 0x1p-53; };
    for (int i = 0; i != 20000; ++i) {
        executive exec;
        auto& m = exec.memory();
        const double base = (i % 3 == 0) ? 1e6 * uniform() : (i % 3 == 1 ? uniform() : -50 * uniform());
        const double sa = base + uniform(), sb = base + 2 * uniform(), sx = base + 0.5 * uniform();
        if (i % 5 != 0) m.write(qt::mem::a, true, sa);
        m.write(qt::mem::b, false, sb);
        m.write(qt::mem::x, 1.0, sx);
        const double at = base + 2.5 * uniform();
        double expected = std::numeric_limits<double>::infinity();
        const auto keep = [&](double stamp, double f) {
            if (at - stamp <= f) expected = std::min(expected, borg::detail::last_within(stamp, f));
        };
        if (i % 5 != 0) keep(sa, 0.5);
        keep(sb, 1.0);
        keep(sx, 0.3);
        const double until = m.fresh_until(at);
        INFO("at " << at << ", stamps " << sa << " " << sb << " " << sx);
        CHECK(until <= expected);
        if (expected != std::numeric_limits<double>::infinity()) {
            CHECK(expected - until <= 1e-13 * (1 + std::abs(expected)));
        }
    }
}
