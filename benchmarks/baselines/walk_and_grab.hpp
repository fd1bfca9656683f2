// benchmarks/baselines/walk_and_grab.hpp - the walk_and_grab graph of
// config/behaviors.config written by hand in plain C++, twice, for borg-bench:
//
//   walk_and_grab_same_semantics: exactly borg's semantics of this graph
//     (tests/baselines checks it against borg's executive, tick by tick),
//     written for speed: the memory is plain fields (each value in its
//     type, and its time stamp); a condition reads the value and the
//     freshness the way borg's memory computes it (now - stamp <=
//     freshness); timeouts are deadlines computed at the start (one
//     comparison, borg_baselines::last_within); and a tick that cannot
//     change anything (nothing written, no status changed by the last tick,
//     no deadline passed since) runs the implementations' update only.
//     (Freshness bounds computed at each write, one comparison at the read,
//     measured slower here: 67 against 54 instructions per tick of
//     borg-bench's loop, since a tick that changes nothing reads no
//     condition.)
//   walk_and_grab_bare: the if-chain a programmer writes first: conditions
//     on the raw latest values (no freshness, no "never written", no time
//     stamps), statuses and timeouts kept.
//
// Both are driven like borg's executive: write_<key>(value, t) for each
// memory key, start(), tick(now), stop(), status_of(instance) and
// failed(instance). The implementations' update is user code, the
// UserCode argument's (approach_update(elapsed) for approach_object_1,
// goto_update(location) for goto_location's implementations), called where
// borg calls update(ctx).
//
// The graph (config/behaviors.config):
//   walk_and_grab   post walk_to_kitchen.finished() and m.wasever(cup.holding == true)
//                   exception m.isnow(robot.battery < 11.0)
//     grab            grab_object; precondition m.isnow(cup.visible == true); stop_on_exception
//                     post closegripper.finished(); exception m.isnow(emptytable == true); timeout 30
//       approach        approach_object; precondition m.isnow(cup.visible == true)
//                       post m.isnow(cup.distance <= 0.05); exception m.isnow(cup.visible == false); timeout 20
//       closegripper    close_gripper; precondition approach.finished()
//                       post m.isnow(cup.holding == true); timeout 5
//     walk_to_kitchen goto_location(kitchen); precondition grab.is_finished()
//                     post m.isnow(locations == kitchen); exception m.isnow(robot.stalled == true); timeout 60
// Freshness: cup.visible, cup.distance, person.visible 0.5 s; robot.stalled 0.3 s; the others 5 s.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

#include "time_bound.hpp"

namespace borg_baselines {

enum class status : std::uint8_t { idle, running, finished, stopped };
/// The enumeration `location` of config/behaviors.config, in its order.
enum class location : std::uint8_t { kitchen, living_room, hallway };

/// The instances of walk_and_grab, parents before children.
enum class instance : std::uint8_t { walk_and_grab, grab, approach, closegripper, walk_to_kitchen };
inline constexpr std::size_t instance_count = 5;

/// Implementations without update code.
struct no_user_code {
    void approach_update(double /*elapsed*/) noexcept {}
    void goto_update(const location& /*target*/) noexcept {}
};

// ============================================================ same semantics

template <class UserCode = no_user_code>
class walk_and_grab_same_semantics {
public:
    UserCode user{};

    // ------------------------------------------------------------ memory
    // Each write keeps the value (in its type) and its time stamp. A NaN
    // into a float key is refused (the old value and stamp stay), as borg's
    // memory refuses it. A key never written has the stamp `never`, which
    // no time is fresh after.

    void write_cup_holding(bool v, double t) noexcept {
        cup_holding_ = v;
        holding_at_ = t;
        holding_ever_ = holding_ever_ || v;  // walk_and_grab's m.wasever(cup.holding == true)
        dirty_ = true;
    }
    void write_cup_visible(bool v, double t) noexcept {
        cup_visible_ = v;
        visible_at_ = t;
        dirty_ = true;
    }
    void write_cup_distance(double v, double t) noexcept {
        if (v != v) return;
        cup_distance_ = v;
        distance_at_ = t;
        dirty_ = true;
    }
    void write_emptytable(bool v, double t) noexcept {
        emptytable_ = v;
        empty_at_ = t;
        dirty_ = true;
    }
    void write_locations(location v, double t) noexcept {
        locations_ = v;
        locations_at_ = t;
        dirty_ = true;
    }
    void write_robot_battery(double v, double t) noexcept {
        if (v != v) return;
        battery_ = v;
        battery_at_ = t;
        dirty_ = true;
    }
    void write_robot_stalled(bool v, double t) noexcept {
        stalled_ = v;
        stalled_at_ = t;
        dirty_ = true;
    }
    /// No condition of the graph reads person.visible: nothing to tick again for.
    void write_person_visible(bool v, double t) noexcept {
        person_visible_ = v;
        person_visible_at_ = t;
    }

    // ------------------------------------------------------------ running

    /// Starts walk_and_grab (a run in progress is stopped first); its
    /// children are idle again.
    void start() noexcept {
        stop();
        st_.fill(status::idle);
        failed_.fill(false);
        deadline_.fill(forever);
        st_[root] = status::running;  // walk_and_grab has no timeout
        started_[root] = now_;
        dirty_ = true;
    }

    /// Stops walk_and_grab and its running children.
    void stop() noexcept {
        if (st_[root] != status::running) return;
        stop_children_of_root();
        end(root, status::stopped);
    }

    /// One tick at `now`. As borg's executive: a first tick at NaN is
    /// skipped, and a time earlier than the last (or NaN) counts as no
    /// time passing.
    void tick(double now) noexcept {
        if (!ticked_) {
            if (now != now) return;
            ticked_ = true;
            now_ = now;
        } else if (now >= now_) {
            now_ = now;
        }
        if (st_[root] != status::running) return;
        if (dirty_ || !(now_ <= quiet_until_)) full_tick();
        else updates();
    }

    // ------------------------------------------------------------ state

    [[nodiscard]] status status_of(instance i) const noexcept { return st_[static_cast<std::size_t>(i)]; }
    [[nodiscard]] bool failed(instance i) const noexcept { return failed_[static_cast<std::size_t>(i)]; }
    [[nodiscard]] double now() const noexcept { return now_; }
    [[nodiscard]] bool cup_holding() const noexcept { return cup_holding_; }
    [[nodiscard]] bool cup_visible() const noexcept { return cup_visible_; }
    [[nodiscard]] double cup_distance() const noexcept { return cup_distance_; }
    [[nodiscard]] bool emptytable() const noexcept { return emptytable_; }
    [[nodiscard]] location locations() const noexcept { return locations_; }
    [[nodiscard]] double robot_battery() const noexcept { return battery_; }
    [[nodiscard]] bool robot_stalled() const noexcept { return stalled_; }
    [[nodiscard]] bool person_visible() const noexcept { return person_visible_; }

private:
    static constexpr std::size_t root = 0, grab = 1, approach = 2, closegripper = 3, walk = 4;

    /// The tick in full: borg's steps for each running instance, children in
    /// declared order, depth first.
    void full_tick() noexcept {
        const double now = now_;
        dirty_ = false;  // set again by any status this tick changes
        // walk_and_grab: postcondition walk_to_kitchen.finished() and m.wasever(cup.holding == true)
        if (st_[walk] == status::finished && holding_ever_) {
            stop_children_of_root();
            end(root, status::finished);
            return;
        }
        // exception m.isnow(robot.battery < 11.0): the failed flag (the root is not stopped on it)
        if (battery_ < 11.0 && fresh(battery_at_, 5.0)) failed_[root] = true;
        // child grab: precondition m.isnow(cup.visible == true)
        if (st_[grab] == status::idle && cup_visible_ && fresh(visible_at_, 0.5)) begin(grab, 30.0);
        if (st_[grab] == status::running) tick_grab(now);
        // child walk_to_kitchen: precondition grab.is_finished()
        if (st_[walk] == status::idle && st_[grab] == status::finished) begin(walk, 60.0);
        if (st_[walk] == status::running) tick_walk(now);
        quiet_until_ = next_change();
    }

    void tick_grab(double now) noexcept {
        // postcondition closegripper.finished()
        if (st_[closegripper] == status::finished) {
            stop_if_running(approach);
            end(grab, status::finished);
            return;
        }
        timeout(grab, now);
        // exception m.isnow(emptytable == true); grab stops on it (stop_on_exception)
        if (emptytable_ && fresh(empty_at_, 5.0)) {
            failed_[grab] = true;
            stop_if_running(approach);
            stop_if_running(closegripper);
            end(grab, status::stopped);
            return;
        }
        // child approach: precondition m.isnow(cup.visible == true)
        if (st_[approach] == status::idle && cup_visible_ && fresh(visible_at_, 0.5)) begin(approach, 20.0);
        if (st_[approach] == status::running) {
            // postcondition m.isnow(cup.distance <= 0.05)
            if (cup_distance_ <= 0.05 && fresh(distance_at_, 0.5)) {
                end(approach, status::finished);
            } else {
                timeout(approach, now);
                // exception m.isnow(cup.visible == false)
                if (!cup_visible_ && fresh(visible_at_, 0.5)) failed_[approach] = true;
                user.approach_update(now - started_[approach]);
            }
        }
        // child closegripper: precondition approach.finished()
        if (st_[closegripper] == status::idle && st_[approach] == status::finished) begin(closegripper, 5.0);
        if (st_[closegripper] == status::running) {
            // postcondition m.isnow(cup.holding == true)
            if (cup_holding_ && fresh(holding_at_, 5.0)) end(closegripper, status::finished);
            else timeout(closegripper, now);
        }
    }

    void tick_walk(double now) noexcept {
        // postcondition m.isnow(locations == self.location), the location kitchen
        if (locations_ == location::kitchen && fresh(locations_at_, 5.0)) {
            end(walk, status::finished);
            return;
        }
        timeout(walk, now);
        // exception m.isnow(robot.stalled == true)
        if (stalled_ && fresh(stalled_at_, 0.3)) failed_[walk] = true;
        user.goto_update(walk_target_);
    }

    /// m.isnow's freshness of a key written at `at`, as borg's memory computes it.
    [[nodiscard]] bool fresh(double at, double freshness) const noexcept { return now_ - at <= freshness; }

    /// A tick that changes nothing: the running implementations' update.
    void updates() noexcept {
        if (st_[approach] == status::running) user.approach_update(now_ - started_[approach]);
        if (st_[walk] == status::running) user.goto_update(walk_target_);
    }

    /// Until when a tick can change nothing, once nothing is written and the
    /// last tick changed no status: the first timeout still to come. Between
    /// two writes a condition of this graph can only turn false (a fact only
    /// grows staler; statuses and latches do not change), and that changes
    /// nothing: a postcondition or
    /// precondition that held already changed a status, an exception that
    /// held already set its flag (or stopped its instance). Only a deadline
    /// passing changes something.
    [[nodiscard]] double next_change() const noexcept {
        double q = deadline_[grab];
        q = deadline_[approach] < q ? deadline_[approach] : q;
        q = deadline_[closegripper] < q ? deadline_[closegripper] : q;
        return deadline_[walk] < q ? deadline_[walk] : q;
    }

    /// The failed flag once now - start > timeout (borg gives the reason once
    /// per attempt; the flag stays).
    void timeout(std::size_t i, double now) noexcept {
        if (now > deadline_[i]) {
            failed_[i] = true;
            deadline_[i] = forever;
        }
    }
    void begin(std::size_t i, double timeout_s) noexcept {
        st_[i] = status::running;
        failed_[i] = false;
        started_[i] = now_;
        deadline_[i] = last_within(now_, timeout_s);
        dirty_ = true;
    }
    void end(std::size_t i, status how) noexcept {
        st_[i] = how;
        deadline_[i] = forever;
        dirty_ = true;
    }
    void stop_if_running(std::size_t i) noexcept {
        if (st_[i] == status::running) end(i, status::stopped);
    }
    void stop_children_of_root() noexcept {
        if (st_[grab] == status::running) {
            stop_if_running(approach);
            stop_if_running(closegripper);
            end(grab, status::stopped);
        }
        stop_if_running(walk);
    }

    // the tick's state
    std::array<status, instance_count> st_{};
    std::array<bool, instance_count> failed_{};
    std::array<double, instance_count> deadline_{forever, forever, forever, forever, forever};
    std::array<double, instance_count> started_{};
    double now_ = 0;
    double quiet_until_ = never;
    bool dirty_ = true;
    bool ticked_ = false;
    bool holding_ever_ = false;
    // the latest values and their stamps
    double holding_at_ = never, visible_at_ = never, distance_at_ = never, empty_at_ = never;
    double locations_at_ = never, battery_at_ = never, stalled_at_ = never, person_visible_at_ = never;
    double cup_distance_ = 0, battery_ = 0;
    bool cup_holding_ = false, cup_visible_ = false, emptytable_ = false, stalled_ = false, person_visible_ = false;
    location locations_ = location::kitchen;
    location walk_target_ = location::kitchen;  // walk_to_kitchen's parameter
};

// ============================================================ bare

template <class UserCode = no_user_code>
class walk_and_grab_bare {
public:
    UserCode user{};

    // The latest values only. Before a first write a key reads as a value
    // that satisfies no condition of the graph's failure or progress (the
    // cup far, the battery full, the robot in the hallway).
    void write_cup_holding(bool v) noexcept {
        cup_holding_ = v;
        holding_ever_ = holding_ever_ || v;  // m.wasever(cup.holding == true)
    }
    void write_cup_visible(bool v) noexcept { cup_visible_ = v; }
    void write_cup_distance(double v) noexcept { cup_distance_ = v; }
    void write_emptytable(bool v) noexcept { emptytable_ = v; }
    void write_locations(location v) noexcept { locations_ = v; }
    void write_robot_battery(double v) noexcept { battery_ = v; }
    void write_robot_stalled(bool v) noexcept { stalled_ = v; }
    void write_person_visible(bool v) noexcept { person_visible_ = v; }

    void start() noexcept {
        stop();
        st_ = {};
        failed_ = {};
        st_[root] = status::running;
        started_[root] = now_;
    }
    void stop() noexcept {
        if (st_[root] != status::running) return;
        stop_children_of_root();
        st_[root] = status::stopped;
    }

    void tick(double now) noexcept {
        now_ = now;
        if (st_[root] != status::running) return;
        if (st_[walk] == status::finished && holding_ever_) {
            stop_children_of_root();
            st_[root] = status::finished;
            return;
        }
        if (battery_ < 11.0) failed_[root] = true;
        if (st_[grab] == status::idle && cup_visible_) begin(grab);
        if (st_[grab] == status::running) tick_grab(now);
        if (st_[walk] == status::idle && st_[grab] == status::finished) begin(walk);
        if (st_[walk] == status::running) {
            if (locations_ == location::kitchen) {
                st_[walk] = status::finished;
            } else {
                if (now - started_[walk] > 60.0) failed_[walk] = true;
                if (stalled_) failed_[walk] = true;
                user.goto_update(walk_target_);
            }
        }
    }

    [[nodiscard]] status status_of(instance i) const noexcept { return st_[static_cast<std::size_t>(i)]; }
    [[nodiscard]] bool failed(instance i) const noexcept { return failed_[static_cast<std::size_t>(i)]; }
    [[nodiscard]] bool person_visible() const noexcept { return person_visible_; }
    [[nodiscard]] bool cup_holding() const noexcept { return cup_holding_; }

private:
    static constexpr std::size_t root = 0, grab = 1, approach = 2, closegripper = 3, walk = 4;

    void tick_grab(double now) noexcept {
        if (st_[closegripper] == status::finished) {
            if (st_[approach] == status::running) st_[approach] = status::stopped;
            st_[grab] = status::finished;
            return;
        }
        if (now - started_[grab] > 30.0) failed_[grab] = true;
        if (emptytable_) {
            failed_[grab] = true;
            stop_children_of_grab();
            st_[grab] = status::stopped;
            return;
        }
        if (st_[approach] == status::idle && cup_visible_) begin(approach);
        if (st_[approach] == status::running) {
            if (cup_distance_ <= 0.05) {
                st_[approach] = status::finished;
            } else {
                if (now - started_[approach] > 20.0) failed_[approach] = true;
                if (!cup_visible_) failed_[approach] = true;
                user.approach_update(now - started_[approach]);
            }
        }
        if (st_[closegripper] == status::idle && st_[approach] == status::finished) begin(closegripper);
        if (st_[closegripper] == status::running) {
            if (cup_holding_) st_[closegripper] = status::finished;
            else if (now - started_[closegripper] > 5.0) failed_[closegripper] = true;
        }
    }

    void begin(std::size_t i) noexcept {
        st_[i] = status::running;
        failed_[i] = false;
        started_[i] = now_;
    }
    void stop_children_of_grab() noexcept {
        if (st_[approach] == status::running) st_[approach] = status::stopped;
        if (st_[closegripper] == status::running) st_[closegripper] = status::stopped;
    }
    void stop_children_of_root() noexcept {
        if (st_[grab] == status::running) {
            stop_children_of_grab();
            st_[grab] = status::stopped;
        }
        if (st_[walk] == status::running) st_[walk] = status::stopped;
    }

    std::array<status, instance_count> st_{};
    std::array<bool, instance_count> failed_{};
    std::array<double, instance_count> started_{};
    double now_ = 0;
    bool holding_ever_ = false;
    double cup_distance_ = 1.0e300, battery_ = 1.0e300;
    bool cup_holding_ = false, cup_visible_ = false, emptytable_ = false, stalled_ = false, person_visible_ = false;
    location locations_ = location::hallway;
    location walk_target_ = location::kitchen;
};

}  // namespace borg_baselines
