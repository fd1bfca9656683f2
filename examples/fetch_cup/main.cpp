// The main demo: fetch the cup from the living-room table of the apartment
// and bring it to the kitchen, on the simulated Pioneer (in-process, on
// simulated time) or on a real one (serial), MobileSim or pioneer-sim (TCP).
//
//   fetch_cup [--robot sim|tcp:HOST:PORT|serial:DEV] [--task fetch_cup|follow_me] [--duration S]
//             [--episodes N] [--stats FILE] [--trace FILE] [--dot FILE] [--seed N]
//             [--empty-table] [--timeout-case] [--realtime] [--world FILE] [--reconnect]
//
// The behaviors are behaviors.config (with config/pioneer.config). The body
// is updated every 10 ms (the simulator steps 10 ms), the behaviors tick at
// 10 Hz. Perception of the cup and of the robot's place comes from the
// simulator's world with --robot sim; otherwise only from the robot's SIPs.
// Prints one line per start, finish, failure, exception and stop, then a
// summary. Exit status 0 when the cup reached the kitchen in every episode.
// The implementations but follow_me's are implementations.hpp, the same
// code as the robot firmware's (firmware/robot/main.cpp).
//
// On a robot's link (tcp:, serial:) every change of the link's status is
// printed (`t=  12.3 s  link     sip_lost: no SIP from ... for 2.0 s: STOP,
// VEL 0 and RVEL 0 sent`). A robot that stops answering (no SIP for 2 s)
// or whose link closes ends the run: the behaviors are stopped, the robot
// has been told to stop, and the demo exits with status 3 ("FAILED: the
// link to the robot is ..."). With --reconnect the client opens the link
// again instead (backoff 0.1 s doubling to 0.5 s), the task's exception
// `m.isnow(robot.connected == false)` fails it while the robot is away, and
// once the robot is back the task starts again (at most 3 times).
#include "behaviors.hpp"

#include <borg/body/body_controller.hpp>
#include <borg/body/in_process_link.hpp>
#include <borg/body/serial_port.hpp>
#include <borg/body/tcp_client.hpp>
#include <borg/executive.hpp>
#include <borg/select/file_storage.hpp>
#include <borg/sim/link.hpp>
#include <borg/sim/robot.hpp>
#include <borg/sim/server.hpp>
#include <borg/sim/world.hpp>

#include <algorithm>
#include <array>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <map>
#include <memory>
#include <numbers>
#include <optional>
#include <span>
#include <sstream>
#include <string>
#include <thread>

#include <CLI/CLI.hpp>
#include <fmt/core.h>

#ifndef FETCH_CUP_WORLD
#define FETCH_CUP_WORLD "apartment.world"
#endif
#ifndef FETCH_CUP_DOT
#define FETCH_CUP_DOT ""
#endif

using namespace borg::body::actions;
using borg::sim::vec2;

// ------------------------------------------------------------ the body

/// What the implementations drive: the Pioneer (whatever its link) and the
/// world's map (the body implementations.hpp asks for). The Pioneer's unit
/// is reached through two function pointers, so the behavior graph is
/// compiled once for every link.
struct robot_body {
    void* unit = nullptr;
    bool (*act_fn)(void*, borg::body::pioneer_action, double) = nullptr;
    void (*velocity_fn)(void*, double, double) = nullptr;
    const borg::sim::world* world = nullptr;

    bool act(borg::body::pioneer_action a, double v = borg::body::command_merger::none) { return act_fn(unit, a, v); }
    void set_velocity(double v, double w) { velocity_fn(unit, v, w); }
    [[nodiscard]] std::optional<vec2> where(fetch::location l) const {
        const auto* p = world->find_location(borg::enum_name(l));
        if (!p) return std::nullopt;
        return p->position;
    }
    [[nodiscard]] std::span<const borg::sim::segment> walls() const { return world->walls(); }
};

template <class Unit>
robot_body make_body(Unit& u, const borg::sim::world& w) {
    return {&u,
            [](void* p, borg::body::pioneer_action a, double v) { return static_cast<Unit*>(p)->act(a, v); },
            [](void* p, double v, double om) { static_cast<Unit*>(p)->set_velocity(v, om); }, &w};
}

// ------------------------------------------------------------ implementations

// A.1: drive forward (slowing down in front of an obstacle); runs until stopped.
struct fetch::follow_me_1 {
    void update(auto& ctx) {
        const auto front = ctx.memory().value(fetch::mem::sonar_front);
        ctx.body().act(MOVEFORWARD, front && *front < 0.6 ? 0.0 : 0.3);
    }
};

// The others, shared with the robot firmware (firmware/robot/main.cpp): the
// host runs their code as it is.
template <class F>
void fetch_cup_user_code(F&& f) {
    f();
}
namespace fetch_cup_ns = fetch;
#include "implementations.hpp"

using fetch_cup_impl::wrap;

// ------------------------------------------------------------ observer

namespace {

struct run_log {
    double origin = 0;  // the clock's reading at the start of the run
    borg::trace_recorder<4096> recorder;
    std::map<std::string, std::map<std::string, int>> chosen;  // behavior -> implementation -> starts (all episodes)
    std::map<std::string, std::map<std::string, int>> chosen_now;  // in this episode
};

struct printer {
    run_log* log = nullptr;
    void on_event(borg::trace_event e) {
        e.at = std::max(0.0, e.at - log->origin);  // from the start of the run (a first start is stamped 0)
        log->recorder.on_event(e);
        switch (e.kind) {
            case borg::trace_event::start:
                ++log->chosen[std::string{e.behavior}][std::string{e.implementation}];
                ++log->chosen_now[std::string{e.behavior}][std::string{e.implementation}];
                fmt::print("t={:6.1f} s  start    {:<16} {} with {}{}{}\n", e.at, e.name, e.behavior, e.implementation,
                           e.detail.empty() ? "" : " : ", e.detail);
                break;
            case borg::trace_event::finish: fmt::print("t={:6.1f} s  finish   {}\n", e.at, e.name); break;
            case borg::trace_event::stop: fmt::print("t={:6.1f} s  stop     {:<16} ({})\n", e.at, e.name, e.detail); break;
            default: fmt::print("t={:6.1f} s  {:<8} {:<16} {}\n", e.at, borg::to_string(e.kind), e.name, e.detail); break;
        }
    }
};

// ------------------------------------------------------------ the robots

struct options {
    std::string robot = "sim";
    std::string task = "fetch_cup";
    double duration = 3.0;
    int episodes = 1;
    std::string stats_path, trace_path, dot_path, world_path = FETCH_CUP_WORLD;
    std::uint64_t seed = 1;
    bool empty_table = false, timeout_case = false, realtime = false, reconnect = false;
};

/// The simulated Pioneer in-process: world, robot, ARCOS server, link, connection, body.
struct sim_robot {
    using endpoint = borg::sim::link_endpoint<8192>;
    using transport = borg::body::in_process_link<endpoint>;
    borg::sim::robot bot;
    borg::sim::arcos_server server;
    borg::sim::in_process sim;
    double* t;  // simulated time: the connection's clock
    borg::body::pioneer_connection<transport, borg::body::manual_clock> conn;
    borg::body::body_controller<transport, 1, borg::body::manual_clock> body;
    sim_robot(const borg::sim::world& w, double& clock, std::uint64_t seed)
        : bot(w, borg::sim::robot_options{.noise = {.enabled = false, .seed = seed}}),
          server(bot),
          sim(server),
          t(&clock),
          conn(transport{sim.client()}, borg::body::manual_clock{&clock}, {.enable_motors = true}),
          body(conn) {}
    void step(double dt) {
        sim.step(dt);
        *t += dt;
    }
    bool connect() {
        return conn.connect([this] { step(0.01); });
    }
};

/// What perception sees in the simulator: the true pose, the location the
/// robot is at, the cup when it is within sensor range or in the gripper.
template <class Memory>
void perceive_sim(Memory& m, const sim_robot& r, const borg::sim::world& w, double t) {
    const auto& p = r.bot.true_pose();
    m.write(fetch::mem::pose_x, p.x, t);
    m.write(fetch::mem::pose_y, p.y, t);
    m.write(fetch::mem::pose_th, wrap(p.th), t);
    for (std::size_t i = 0; i != borg::enumeration_traits<fetch::location>::names.size(); ++i) {
        const auto* l = w.find_location(borg::enumeration_traits<fetch::location>::names[i]);
        if (l && std::hypot(l->position.x - p.x, l->position.y - p.y) < 0.2)
            m.write(fetch::mem::locations, static_cast<fetch::location>(i), t);
    }
    constexpr double sensor_range = 2.0;
    const int cup = w.object_index("cup");
    const auto* table = w.find_location("table");
    if (cup < 0) {  // --empty-table: nothing there
        m.write(fetch::mem::cup_visible, false, t);
        m.write(fetch::mem::cup_holding, false, t);
        if (table && std::hypot(table->position.x - p.x, table->position.y - p.y) < sensor_range)
            m.write(fetch::mem::emptytable, true, t);
        return;
    }
    const vec2 c = r.bot.object_position(static_cast<std::size_t>(cup));
    const bool held = r.bot.held_object() == cup;
    const vec2 local = p.to_local(c);
    const double d = std::hypot(local.x, local.y);
    const bool visible = held || d < sensor_range;
    m.write(fetch::mem::cup_visible, visible, t);
    m.write(fetch::mem::cup_holding, held, t);
    if (visible) {
        m.write(fetch::mem::cup_distance, d, t);
        m.write(fetch::mem::cup_bearing, std::atan2(local.y, local.x), t);
        m.write(fetch::mem::emptytable, false, t);
    }
}

/// Perception from SIPs only: the pose is the odometry from the world's
/// start pose; the cup is held when the paddles are closed with something in the inner beam.
template <class Memory>
void perceive_sips(Memory& m, const borg::sim::world& w, double t) {
    const auto x = m.value(fetch::mem::robot_x);
    const auto y = m.value(fetch::mem::robot_y);
    const auto th = m.value(fetch::mem::robot_th);
    if (!x || !y || !th) return;
    const vec2 p = w.start.to_world({*x, *y});
    const double heading = wrap(w.start.th + *th);
    m.write(fetch::mem::pose_x, p.x, t);
    m.write(fetch::mem::pose_y, p.y, t);
    m.write(fetch::mem::pose_th, heading, t);
    for (std::size_t i = 0; i != borg::enumeration_traits<fetch::location>::names.size(); ++i) {
        const auto* l = w.find_location(borg::enumeration_traits<fetch::location>::names[i]);
        if (l && std::hypot(l->position.x - p.x, l->position.y - p.y) < 0.2)
            m.write(fetch::mem::locations, static_cast<fetch::location>(i), t);
    }
    const auto beam = m.value(fetch::mem::gripper_beam);
    const auto closed = m.value(fetch::mem::gripper_closed);
    m.write(fetch::mem::cup_holding, beam.value_or(false) && closed.value_or(false), t);
}

bool load_world(const options& o, borg::sim::world& w) {
    std::ifstream in(o.world_path);
    if (!in) {
        fmt::print(stderr, "fetch_cup: cannot read the world {}: {}\n", o.world_path, std::strerror(errno));
        return false;
    }
    std::string text, line;
    while (std::getline(in, line)) {
        // --empty-table: the cup is not in the world
        if (o.empty_table && line.rfind("object", 0) == 0) continue;
        text += line;
        text += '\n';
    }
    const auto err = borg::sim::parse_world(text, w);
    if (!err.ok()) {
        fmt::print(stderr, "{}:{}: {}\n", o.world_path, err.line, err.message);
        return false;
    }
    return true;
}

struct episode_result {
    bool ok = false;
    bool link_lost = false;
    double seconds = 0;
    std::uint64_t ticks = 0;
    double distance = 0;
};

/// Updates the body every 10 ms and ticks the executive after each SIP (at
/// 10 Hz, as ARIA runs its robot loop; every 0.15 s if no SIP came), until
/// the root is done (or failed, or `limit` s, or `link_ok()` says the robot
/// is gone). `step(dt)` lets dt pass, `update(memory)` is the body's (it
/// returns the SIPs decoded), `now()` is its clock, `perceive(memory, t)`
/// writes what perception sees.
template <class Exec, class Update, class Step, class Now, class Perceive, class LinkOk>
episode_result run_episode(Exec& exec, Update&& update, Step&& step, Now&& now, Perceive&& perceive, LinkOk&& link_ok,
                           double limit, bool run_forever) {
    episode_result r;
    const std::uint64_t ticks_before = exec.ticks();
    const double begin = now();
    std::optional<vec2> last;
    exec.start({});
    double last_tick = begin - 1;
    for (;;) {
        step(0.01);
        const std::size_t sips = update(exec.memory());
        if (!link_ok()) {
            exec.stop();  // the robot is gone: stop every behavior
            r.link_lost = true;
            break;
        }
        const double t = now();
        if (!((sips != 0 && t - last_tick >= 0.05) || t - last_tick >= 0.15)) continue;
        last_tick = t;
        perceive(exec.memory(), t);
        exec.tick(t);
        const auto x = exec.memory().value(fetch::mem::pose_x);
        const auto y = exec.memory().value(fetch::mem::pose_y);
        if (x && y) {
            if (last) r.distance += std::hypot(*x - last->x, *y - last->y);
            last = vec2{*x, *y};
        }
        if (exec.failed()) {
            exec.stop();  // the caller of the root decides: a failure ends the run
            break;
        }
        if (exec.status() != borg::status::running) break;
        if (t - begin >= limit) {
            if (!run_forever) fmt::print("t={:6.1f} s  giving up after {:.0f} s\n", t, limit);
            exec.stop();
            break;
        }
    }
    r.seconds = now() - begin;
    r.ticks = exec.ticks() - ticks_before;
    r.ok = exec.status() == borg::status::finished;
    return r;
}

template <class Exec>
void print_learned(Exec& exec, run_log& log) {
    fmt::print("\nimplementations chosen (this episode) and what the selectors learned (runs, successes, mean duration):\n");
    exec.for_each_selector([&](std::string_view behavior, const auto& names, const auto& selector) {
        for (std::size_t i = 0; i != names.size(); ++i) {
            const auto& a = selector.stats(i);
            const auto& now = log.chosen_now[std::string{behavior}];
            const auto it = now.find(std::string{names[i]});
            fmt::print("  {:<16} {:<24} chosen {:>2}   learned {:>4} {:>4} {:>7.2f} s\n", behavior, names[i],
                       it == now.end() ? 0 : it->second, a.plays, a.successes, a.durations.mean);
        }
    });
}

template <class Exec>
int finish_run(Exec& exec, run_log& log, const options& o, bool all_ok) {
    const auto& g = log.chosen["goto_location"];
    auto count = [&](const char* n) {
        const auto it = g.find(n);
        return it == g.end() ? 0 : it->second;
    };
    fmt::print("\ngoto_location chosen: goto_location_direct={} goto_location_waypoints={}\n",
               count("goto_location_direct"), count("goto_location_waypoints"));
    if (!o.stats_path.empty()) {
        if (!borg::save(exec, o.stats_path.c_str())) {
            fmt::print(stderr, "fetch_cup: cannot save the stats to {}\n", o.stats_path);
            return 2;
        }
        fmt::print("stats saved to {}\n", o.stats_path);
    }
    if (!o.trace_path.empty()) {
        std::FILE* f = std::fopen(o.trace_path.c_str(), "w");
        if (!f || !log.recorder.write_chrome_trace(f)) {
            fmt::print(stderr, "fetch_cup: cannot write {}: {}\n", o.trace_path, std::strerror(errno));
            if (f) std::fclose(f);
            return 2;
        }
        std::fclose(f);
        fmt::print("trace written to {}\n", o.trace_path);
    }
    return all_ok ? 0 : 1;
}

template <class Exec>
void load_stats(Exec& exec, const options& o) {
    if (!o.stats_path.empty()) fmt::print("{}\n", borg::load(exec, o.stats_path.c_str()).text());
}

// ---- the simulated Pioneer

template <class Root>
int run_sim(const options& o, const borg::sim::world& w) {
    using executive = borg::executive<Root, robot_body, printer>;
    static run_log log;
    static robot_body body;
    static executive exec{body, printer{&log}, o.seed};
    load_stats(exec, o);
    double t = 0;  // the client's and the simulator's clock, across episodes
    const auto wall_start = std::chrono::steady_clock::now();
    bool all_ok = true;
    for (int episode = 1; episode <= o.episodes; ++episode) {
        if (o.episodes > 1) fmt::print("\nepisode {}\n", episode);
        log.chosen_now.clear();
        auto r = std::make_unique<sim_robot>(w, t, o.seed + static_cast<std::uint64_t>(episode));
        if (!r->connect()) {
            fmt::print(stderr, "fetch_cup: cannot connect to the simulated Pioneer: {}\n", std::string{r->conn.error()});
            return 1;
        }
        if (o.timeout_case) {
            r->bot.set_max_velocity(0.01);  // worn-out motors: every drive times out
            fmt::print("--timeout-case: the robot cannot drive faster than 1 cm/s\n");
        }
        body = make_body(r->body.pioneer(0), w);
        const double t0 = t;
        auto step = [&](double dt) {
            r->step(dt);
            if (o.realtime)
                std::this_thread::sleep_until(wall_start + std::chrono::duration<double>(t));
        };
        auto update = [&](auto& m) { return r->body.update(m); };
        auto now = [&] { return r->body.now(); };
        auto perceive = [&](auto& m, double at) { perceive_sim(m, *r, w, at); };
        auto link_ok = [] { return true; };
        const bool forever = std::is_same_v<Root, fetch::follow_me>;
        const double start_x = r->bot.true_pose().x;
        const auto res =
            run_episode(exec, update, step, now, perceive, link_ok, forever ? o.duration : 300.0, forever);
        // let the robot stop
        r->body.pioneer(0).stop();
        for (int i = 0; i != 100; ++i) {
            r->step(0.01);
            r->body.update(exec.memory());
        }
        const auto& p = r->bot.true_pose();
        bool ok = false;
        if constexpr (std::is_same_v<Root, fetch::follow_me>) {
            ok = p.x > start_x + 0.2;
            fmt::print("\nfollow_me for {:.1f} s simulated, {} ticks: robot.x {:.2f} -> {:.2f} m (world x {:.2f} -> {:.2f}), {}\n",
                       res.seconds, res.ticks, 0.0, *exec.memory().value(fetch::mem::robot_x), start_x, p.x,
                       ok ? "moved forward" : "DID NOT MOVE");
        } else {
            const int cup = w.object_index("cup");
            const vec2 c = cup >= 0 ? r->bot.object_position(static_cast<std::size_t>(cup)) : vec2{-100, -100};
            const vec2 k = w.find_location("kitchen")->position;
            const double off = std::hypot(c.x - k.x, c.y - k.y);
            ok = res.ok && off < 0.6;
            fmt::print("\n{} after {} ticks, {:.1f} s simulated, {:.1f} m driven: ", ok ? "DONE" : "FAILED", res.ticks,
                       t - t0, res.distance);
            if (cup < 0)
                fmt::print("there was no cup on the table; the robot is at ({:.2f}, {:.2f})\n", p.x, p.y);
            else
                fmt::print("the cup is at ({:.2f}, {:.2f}), {:.2f} m from the kitchen ({:.2f}, {:.2f}), {}\n", c.x, c.y,
                           off, k.x, k.y, r->bot.held_object() == cup ? "in the gripper" : "not in the gripper");
            for (const auto& reason : exec.reasons()) fmt::print("  fetch_cup failed: {}\n", reason.text);
            print_learned(exec, log);
        }
        all_ok = all_ok && ok;
    }
    return finish_run(exec, log, o, all_ok);
}

// ---- a robot on a serial port or TCP (real, MobileSim, pioneer-sim)

/// Prints the link's status and message when the status changed.
template <class Connection>
struct link_watch {
    const Connection* conn;
    const run_log* log;
    borg::body::link_status last = borg::body::link_status::idle;
    void operator()() {
        const auto st = conn->status();
        if (st == last) return;
        last = st;
        fmt::print("t={:6.1f} s  link     {}: {}\n", conn->now() - log->origin, borg::body::to_string(st),
                   conn->message());
    }
};

template <class Connection>
void print_link_stats(const Connection& conn) {
    const auto& d = conn.decoder_stats();
    const auto& c = conn.stats();
    fmt::print("link stats: {} packets, bad checksums {}, bad lengths {}, truncated {}, resyncs {} ({} junk bytes), "
               "unreadable SIPs {}, unreadable CONFIGs {}, SIP losses {}, motor stops {}, reconnects {}\n",
               d.packets, d.bad_checksum, d.bad_length, d.truncated, d.dropped(), d.skipped_bytes, c.bad_sips,
               c.bad_configs, c.sip_losses, c.motor_stops, c.reconnects);
}

template <class Root, class Transport>
int run_real(const options& o, const borg::sim::world& w, Transport link) {
    using executive = borg::executive<Root, robot_body, printer>;
    static run_log log;
    static robot_body body;
    static executive exec{body, printer{&log}, o.seed};
    load_stats(exec, o);
    borg::body::connection_options co{.enable_motors = true};
    co.reconnect.enabled = o.reconnect;
    borg::body::pioneer_connection<Transport> conn{std::move(link), co};
    log.origin = conn.now();
    link_watch<decltype(conn)> watch{&conn, &log};
    if (!conn.connect()) {
        fmt::print(stderr, "fetch_cup: {}\n", std::string{conn.error()});
        return 1;
    }
    watch();
    borg::body::body_controller ctl{conn};
    body = make_body(ctl.pioneer(0), w);
    auto step = [&](double) { std::this_thread::sleep_for(std::chrono::milliseconds(10)); };
    auto update = [&](auto& m) { return ctl.update(m); };
    auto now = [&] { return ctl.now(); };
    auto perceive = [&](auto& m, double at) { perceive_sips(m, w, at); };
    // Without --reconnect a robot that stopped answering, or whose link
    // closed, ends the episode at once; with it, the task's exception
    // (robot.connected == false) ends it and the link comes back.
    auto link_ok = [&] {
        watch();
        return o.reconnect || conn.status() == borg::body::link_status::connected;
    };
    auto lost = [&] {
        fmt::print("\nFAILED: the link to the robot is {}: {}\n", borg::body::to_string(conn.status()), conn.message());
        print_link_stats(conn);
        conn.disconnect();                // ENABLE 0 and CLOSE if the link still takes them
        finish_run(exec, log, o, false);  // the stats and the trace are still written
        return 3;
    };
    bool all_ok = true;
    const bool forever = std::is_same_v<Root, fetch::follow_me>;
    for (int episode = 1; episode <= o.episodes; ++episode) {
        if (o.episodes > 1) fmt::print("\nepisode {}\n", episode);
        log.chosen_now.clear();
        episode_result res;
        for (int attempt = 0;; ++attempt) {
            res = run_episode(exec, update, step, now, perceive, link_ok, forever ? o.duration : 300.0, forever);
            if (res.link_lost) return lost();
            if (!o.reconnect || conn.connected() || attempt == 3) break;
            // --reconnect: the robot went away during the task; wait for it (30 s at most) and start again.
            const double until = ctl.now() + 30.0;
            while (!conn.connected() && ctl.now() < until) {
                step(0.01);
                ctl.update(exec.memory());
                watch();
            }
            if (!conn.connected()) return lost();
            fmt::print("t={:6.1f} s  the robot is back: starting the task again\n", ctl.now() - log.origin);
        }
        ctl.pioneer(0).stop();
        for (int i = 0; i != 50; ++i) {
            step(0.01);
            ctl.update(exec.memory());
            watch();
        }
        const auto x = exec.memory().value(fetch::mem::pose_x);
        const auto y = exec.memory().value(fetch::mem::pose_y);
        const auto k = w.find_location("kitchen")->position;
        const bool at_kitchen = x && y && std::hypot(*x - k.x, *y - k.y) < 0.6;
        const bool ok = forever ? res.distance > 0.2 : res.ok && at_kitchen;
        fmt::print("\n{} after {} ticks, {:.1f} s, {:.1f} m driven (odometry)\n", ok ? "DONE" : "FAILED", res.ticks,
                   res.seconds, res.distance);
        for (const auto& reason : exec.reasons()) fmt::print("  {} failed: {}\n", Root::name, reason.text);
        if (!forever) print_learned(exec, log);
        all_ok = all_ok && ok;
    }
    print_link_stats(conn);
    conn.disconnect();
    return finish_run(exec, log, o, all_ok);
}

template <class Root>
int run(const options& o, const borg::sim::world& w) {
    if (o.robot == "sim") {
        fmt::print("robot: the simulated Pioneer in-process, world {}{}, {}\n", w.name.view(),
                   o.empty_table ? " without the cup" : "", o.realtime ? "in real time" : "as fast as possible");
        return run_sim<Root>(o, w);
    }
    fmt::print("robot: {}; the cup perception is simulated only with --robot sim: here the cup is known from the "
               "gripper's beams only, the pose from odometry from the world's start pose\n",
               o.robot);
    if (o.robot.rfind("tcp:", 0) == 0) {
        const std::string rest = o.robot.substr(4);
        const auto colon = rest.rfind(':');
        if (colon == std::string::npos) {
            fmt::print(stderr, "fetch_cup: --robot tcp:HOST:PORT\n");
            return 2;
        }
        const int port = std::atoi(rest.c_str() + colon + 1);
        auto link = borg::body::tcp_client::connect(rest.substr(0, colon), static_cast<std::uint16_t>(port), 3.0);
        if (!link) {
            fmt::print(stderr, "fetch_cup: {}\n", link.error());
            return 1;
        }
        return run_real<Root>(o, w, std::move(*link));
    }
    if (o.robot.rfind("serial:", 0) == 0) {
        auto link = borg::body::serial_port::open(o.robot.substr(7), 9600);
        if (!link) {
            fmt::print(stderr, "fetch_cup: {}\n", link.error());
            return 1;
        }
        return run_real<Root>(o, w, std::move(*link));
    }
    fmt::print(stderr, "fetch_cup: --robot sim, tcp:HOST:PORT or serial:DEVICE, not {}\n", o.robot);
    return 2;
}

}  // namespace

int main(int argc, char** argv) {
    CLI::App app{"fetch_cup: fetch the cup from the table and bring it to the kitchen, on the Pioneer"};
    options o;
    app.add_option("--robot", o.robot, "sim (default), tcp:HOST:PORT or serial:DEVICE");
    app.add_option("--task", o.task, "fetch_cup (default) or follow_me")->check(CLI::IsMember({"fetch_cup", "follow_me"}));
    app.add_option("--duration", o.duration, "seconds follow_me runs")->check(CLI::PositiveNumber);
    app.add_option("--episodes", o.episodes, "run the task this many times, learning as it goes")->check(CLI::Range(1, 100000));
    app.add_option("--stats", o.stats_path, "load the selectors' stats from this file first, save them after");
    app.add_option("--trace", o.trace_path, "write the run as Chrome trace JSON (open it in Perfetto)");
    app.add_option("--dot", o.dot_path, "write the behavior graph (Graphviz) to this file");
    app.add_option("--seed", o.seed, "seed of the implementation selectors");
    app.add_option("--world", o.world_path, "the world file (sim/worlds/apartment.world by default)");
    app.add_flag("--empty-table", o.empty_table, "the cup is not on the table: grabbing fails through its exception");
    app.add_flag("--timeout-case", o.timeout_case, "the simulated robot is too slow: goto_location times out");
    app.add_flag("--realtime", o.realtime, "run the simulation at wall-clock speed");
    app.add_flag("--reconnect", o.reconnect,
                 "on a robot's link: open the link again when it is lost, and start the task again");
    CLI11_PARSE(app, argc, argv);
    std::setvbuf(stdout, nullptr, _IOLBF, 0);  // one line at a time, also into a pipe

    if (!o.dot_path.empty()) {
        std::ifstream in(FETCH_CUP_DOT);
        std::ofstream out(o.dot_path);
        if (!in || !(out << in.rdbuf())) {
            fmt::print(stderr, "fetch_cup: cannot copy the behavior graph {} to {}\n", FETCH_CUP_DOT, o.dot_path);
            return 2;
        }
        fmt::print("behavior graph written to {}\n", o.dot_path);
    }
    borg::sim::world w;
    if (!load_world(o, w)) return 2;
    return o.task == "follow_me" ? run<fetch::follow_me>(o, w) : run<fetch::fetch_cup>(o, w);
}
