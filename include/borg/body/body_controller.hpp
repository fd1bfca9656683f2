// borg/body/body_controller.hpp - the body behaviors drive: its Pioneers,
// their merged commands, their state in memory.
//
//   borg::body::pioneer_connection robot{std::move(*tcp), {.enable_motors = true}};
//   robot.connect();
//   borg::body::body_controller body{robot};
//   borg::executive<my::root, decltype(body)> exec{body};
//   for (;;) { body.update(exec.memory()); exec.tick(body.now()); }
//
//   // in an implementation's update(ctx):
//   auto& pioneer = ctx.body().pioneer(0);
//   pioneer.act(MOVEFORWARD, 0.3);         // the architecture's pioneer.do(MOVEFORWARD, speed)
//   pioneer.set_velocity(0.2, 0.1);        // m/s, rad/s
//   pioneer.act(MOVE, 0.5);                // in on_start: drive 0.5 m once, then stop
//
// `do` is a C++ keyword: the architecture's `pioneer.do(action, value)` is
// `pioneer.act(action, value)` here (MOVEFORWARD, MOVEBACKWARD, TURNLEFT,
// TURNRIGHT, STOP, E_STOP, HEADING, MOVE, DHEAD, SETV, SETA, SETRV, SETRA,
// OPEN, CLOSE, LIFT_UP, LIFT_DOWN, LIFT_CARRY, GRIP_PRESSURE, ...; see
// pioneer_commands.hpp, which says which requests are set points re-sent
// by the keep-alive, which are one-shot (MOVE, DHEAD: ask once), and why
// one is refused: last_refusal()). Every request of every behavior during a cycle
// is merged, the latest per channel winning, and goes out once per robot
// cycle from update(), with the keep-alive the robot's watchdog needs. The
// cycle is paced by the robot's SIPs, as ARIA paces its own: the merged
// commands go out in the update() after the one that decoded a new SIP (at
// most once per half cycle), so a loop that ticks the behaviors when a SIP
// came (`if (body.update(memory)) exec.tick(body.now());`) sends what the
// tick asked for with the next update, and a robot that stopped answering
// is sent nothing more until the link is declared lost, and then only
// STOP, VEL 0 and RVEL 0. E_STOP
// alone goes out at once. update() does all the I/O and never blocks; its
// time is the connections' clock (body.now()), the one the executive
// should tick on.
//
// A loop that sleeps between interrupts (an MCU) need not update at every
// wake-up: next_due() says when update() has work with no new byte (the
// connection's timers, the SIP's commands still to go, robot.connected
// stamped again a robot cycle after the last update), so
//   if (bytes_came || body.now() >= body.next_due()) body.update(memory);
// does the same as updating every time, for a fraction of the cost.
//
// Several Pioneers: one connection each, and a key prefix each for their
// state in memory (robot_keys.hpp; the config declares each robot's keys
// with borg_pioneer_config(<prefix> <var>) in CMake):
//
//   borg::body::body_controller body{borg::body::robot_keys<"left.", "right.">{}, left_conn, right_conn};
//   body.update(exec.memory());   // left.robot.x ... from pioneer(0), right.robot.x ... from pioneer(1)
//   ctx.body().pioneer(1).act(TURNLEFT, 0.5);   // only pioneer(1)'s merger, sent only to it
//
// Each unit merges its own requests and sends them on its own connection
// when its own SIP cycle is due. All connections of one body are of one
// transport type and one clock type, and their clocks must read one time
// base (the steady clock, or one simulated time): now() is pioneer(0)'s
// clock, and every unit's state is stamped with it. A body of one Pioneer
// writes the plain keys (robot.x ...); a body of several without
// robot_keys may update() but update(memory) is a build error, since they
// cannot all write the same keys.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <tuple>
#include <utility>

#include "borg/body/arcos/commands.hpp"
#include "borg/body/arcos/robot_params.hpp"
#include "borg/body/command_confirmation.hpp"
#include "borg/body/pioneer_commands.hpp"
#include "borg/body/pioneer_connection.hpp"
#include "borg/body/robot_keys.hpp"
#include "borg/body/robot_memory.hpp"
#include "borg/body/transport.hpp"
#include "borg/time.hpp"

namespace borg::body {

/// One Pioneer as behaviors see it: requests go into its merger; update()
/// sends them. A unit without a connection (pioneer(i) for an i the body
/// does not have) takes every request and does nothing.
template <transport Transport, connection_clock Clock = steady_clock_seconds>
class pioneer_unit {
public:
    using connection_type = pioneer_connection<Transport, Clock>;

    constexpr pioneer_unit() noexcept = default;
    constexpr explicit pioneer_unit(connection_type& c, const command_options& o = {}) noexcept
        : conn_(&c), commands_(o) {}

    // ------------------------------------------------------------ requests (merged per cycle)

    /// The architecture's pioneer.do(action, value): value in m/s, rad/s or rad.
    bool act(pioneer_action a, double value = command_merger::none) noexcept {
        if (a == pioneer_action::e_stop) {
            e_stop();
            return true;
        }
        const bool ok = commands_.act(a, value);
        if (ok) confirm_.requested(a, now());
        return ok;
    }
    /// Translation m/s and rotation rad/s.
    void set_velocity(double v, double w) noexcept { commands_.set_velocity(v, w); }
    void set_translation(double v) noexcept { commands_.set_translation(v); }
    void set_rotation(double w) noexcept { commands_.set_rotation(w); }
    /// Absolute heading, rad, in the odometry frame.
    void set_heading(double th) noexcept { commands_.set_heading(th); }
    /// Wheel speeds, m/s.
    void set_wheels(double left, double right) noexcept { commands_.set_wheels(left, right); }
    /// One-shot (MOVE, DHEAD; ask once, not in every update): drive `d` m, turn by `dth` rad (at most pi).
    bool move_by(double d) noexcept { return commands_.move_by(d); }
    bool turn_by(double dth) noexcept { return commands_.turn_by(dth); }
    /// Limits, sent when they change: SETV m/s, SETA m/s^2 (accel, decel), SETRV rad/s, SETRA rad/s^2.
    bool set_max_velocity(double v) noexcept { return commands_.set_max_velocity(v); }
    bool set_acceleration(double a) noexcept { return commands_.set_acceleration(a); }
    bool set_deceleration(double a) noexcept { return commands_.set_deceleration(a); }
    bool set_max_rot_velocity(double w) noexcept { return commands_.set_max_rot_velocity(w); }
    bool set_rot_acceleration(double a) noexcept { return commands_.set_rot_acceleration(a); }
    bool set_rot_deceleration(double a) noexcept { return commands_.set_rot_deceleration(a); }
    /// The squeeze time after contact, s (GRIPPER 16); run the lift `t` s, + up, - down, once (GRIPPER 17).
    bool set_grip_pressure(seconds t) noexcept { return commands_.set_grip_pressure(t); }
    bool lift_carry(seconds t) noexcept { return commands_.lift_carry(t); }
    /// Why the last request was refused (the action and the reason).
    [[nodiscard]] const request_refusal& last_refusal() const noexcept { return commands_.last_refusal(); }
    void gripper(gripper_request g) noexcept {
        commands_.gripper(g);
        confirm_.gripper(g, now());
    }
    void enable_motors(bool on) noexcept {
        commands_.enable_motors(on);
        confirm_.motors(on, now());
    }
    /// The requests followed until the SIPs show them (ENABLE, gripper), and how often one was asked again.
    [[nodiscard]] const command_confirmation& confirmations() const noexcept { return confirm_; }
    /// Translation and rotation 0, and STOP, with the next cycle.
    void stop() noexcept { commands_.stop(); }
    /// E_STOP now (not merged, not waiting for the cycle).
    void e_stop() noexcept {
        commands_.e_stop();
        if (conn_ && conn_->session_open()) {
            commands_.emit(conn_->now(), params(), [this](const arcos::packet& p) { conn_->send(p); });
        }
    }

    // ------------------------------------------------------------ state

    [[nodiscard]] const pioneer_state& state() const noexcept { return conn_ ? conn_->state() : empty_state(); }
    /// The connection's time (0 for a unit without one).
    [[nodiscard]] seconds now() const noexcept { return conn_ ? conn_->now() : 0.0; }
    [[nodiscard]] link_status status() const noexcept { return conn_ ? conn_->status() : link_status::idle; }
    [[nodiscard]] bool connected() const noexcept { return conn_ && conn_->connected(); }
    [[nodiscard]] bool exists() const noexcept { return conn_ != nullptr; }
    [[nodiscard]] connection_type* connection() noexcept { return conn_; }
    [[nodiscard]] const command_merger& commands() const noexcept { return commands_; }
    [[nodiscard]] const arcos::robot_params& params() const noexcept {
        return conn_ && conn_->params() ? *conn_->params() : arcos::p3dx_sh;
    }
    /// Packets the merger sent in the last cycles (since construction).
    [[nodiscard]] std::uint64_t packets_sent() const noexcept { return packets_sent_; }
    /// The time of the last update() (its connection's clock, read once per update).
    [[nodiscard]] seconds updated_at() const noexcept { return last_now_; }
    /// When update() has work to do if no byte arrives: at once while the
    /// last SIP's commands are still to go out (they go in the update after
    /// the SIP's), else the connection's next_due(); and at the latest one
    /// robot cycle (0.1 s) after the last update, so that robot.connected,
    /// which every update(memory) stamps, is never more than a cycle older
    /// than an update at every wake-up keeps it. SIPs flowing do that on
    /// their own; this is for when they do not (connecting, lost, closed,
    /// and the sip_timeout before a loss is declared, when the status is
    /// still connected). +infinity without a connection.
    [[nodiscard]] seconds next_due() const noexcept {
        if (!conn_) return std::numeric_limits<seconds>::infinity();
        if (sip_pending_) return last_now_;
        const seconds due = conn_->next_due();
        const seconds refresh = last_now_ + 0.1;
        return refresh < due ? refresh : due;
    }

    // ------------------------------------------------------------ I/O

    /// The connection's update, then the merged requests if a SIP came and
    /// a cycle is due. Returns the SIPs decoded.
    std::size_t update() noexcept {
        if (!conn_) return 0;
        const std::size_t sips = conn_->update();
        const seconds now = conn_->updated_at();
        last_now_ = now;
        const link_status st = conn_->status();
        if (st == link_status::sip_lost && last_status_ == link_status::connected) commands_.robot_was_stopped(now);
        if (st == link_status::connected && last_status_ != link_status::connected &&
            last_status_ != link_status::sip_lost) {
            commands_.new_session();
            confirm_.forget();
            if (conn_->options().enable_motors) confirm_.motors(true, now);
            if (const unsigned ms = conn_->sip_cycle_ms(); ms >= 10) commands_.set_cycle(ms / 1000.0);
        }
        last_status_ = st;
        // One command cycle per SIP, in the update after the one that
        // decoded it: a loop `update(); tick();` that ticks on SIPs sends
        // what its tick asked for at once.
        if (st == link_status::connected && sip_pending_) {
            packets_sent_ += static_cast<std::uint64_t>(
                commands_.emit(now, params(), [this](const arcos::packet& p) { conn_->send(p); }, true));
        }
        sip_pending_ = st == link_status::connected && sips != 0;
        if (sip_pending_) confirm_.check(conn_->state().sip, now, commands_);
        return sips;
    }

private:
    static const pioneer_state& empty_state() noexcept {
        static const pioneer_state s{};
        return s;
    }

    connection_type* conn_ = nullptr;
    command_merger commands_{};
    link_status last_status_ = link_status::idle;
    bool sip_pending_ = false;  // a SIP came in the last update: its command cycle is due
    command_confirmation confirm_{};
    seconds last_now_ = 0;
    std::uint64_t packets_sent_ = 0;
};

/// The body of N Pioneers on transports of one type and one clock; Keys
/// (robot_keys<"left.", "right.">) is the key prefix of each one's state in
/// memory, robot_keys<> the plain keys of a one-Pioneer body.
template <transport Transport, std::size_t N = 1, connection_clock Clock = steady_clock_seconds,
          class Keys = robot_keys<>>
class body_controller {
    static_assert(is_robot_keys_v<Keys>, "borg body: body_controller's Keys is borg::body::robot_keys<\"prefix.\", ...>");
    static_assert(Keys::size == 0 || Keys::size == N,
                  "borg body: robot_keys<...> takes one key prefix per connection of the body");
    static_assert(distinct_prefixes(Keys{}), "borg body: two Pioneers of one body have the same key prefix");

public:
    using pioneer_type = pioneer_unit<Transport, Clock>;
    using connection_type = pioneer_connection<Transport, Clock>;
    using keys_type = Keys;
    static constexpr std::size_t size = N;

    template <class... C>
        requires(sizeof...(C) + 1 == N)
    constexpr explicit body_controller(connection_type& first, C&... rest) noexcept
        : units_{pioneer_type{first}, pioneer_type{rest}...} {}

    template <class... C>
        requires(sizeof...(C) + 1 == N)
    constexpr body_controller(const command_options& o, connection_type& first, C&... rest) noexcept
        : units_{pioneer_type{first, o}, pioneer_type{rest, o}...} {}

    /// The same, with the key prefix of each Pioneer's state:
    /// body_controller body{robot_keys<"left.", "right.">{}, left_conn, right_conn}.
    template <class... C>
        requires(is_robot_keys_v<Keys> && sizeof...(C) + 1 == N)
    constexpr body_controller(Keys, connection_type& first, C&... rest) noexcept
        : units_{pioneer_type{first}, pioneer_type{rest}...} {}

    template <class... C>
        requires(is_robot_keys_v<Keys> && sizeof...(C) + 1 == N)
    constexpr body_controller(Keys, const command_options& o, connection_type& first, C&... rest) noexcept
        : units_{pioneer_type{first, o}, pioneer_type{rest, o}...} {}

    /// The time of the first Pioneer's connection: tick the executive on it
    /// (the other connections' clocks must read the same time base).
    [[nodiscard]] seconds now() const noexcept { return units_[0].now(); }

    /// The architecture's self.body.pioneer(i); an i out of range gives a
    /// unit that does nothing.
    [[nodiscard]] pioneer_type& pioneer(std::size_t i = 0) noexcept { return i < N ? units_[i] : nowhere_; }
    [[nodiscard]] const pioneer_type& pioneer(std::size_t i = 0) const noexcept { return i < N ? units_[i] : nowhere_; }

    /// Reads and decodes what arrived, sends the merged requests when due.
    /// Never blocks. Returns the SIPs decoded (all units).
    /// The earliest next_due() of the Pioneers: an event-driven loop calls
    /// update() when a byte came or now() >= next_due() (pioneer_connection::next_due()).
    [[nodiscard]] seconds next_due() const noexcept {
        seconds due = std::numeric_limits<seconds>::infinity();
        for (const auto& u : units_) due = u.next_due() < due ? u.next_due() : due;
        return due;
    }

    std::size_t update() noexcept {
        std::size_t sips = 0;
        for (auto& u : units_) sips += u.update();
        return sips;
    }
    /// update(), then each Pioneer's state into memory at now(): every key
    /// after a SIP of that Pioneer, robot.connected on every call; pioneer(i)
    /// writes its keys with the i-th prefix of Keys (the plain keys for a
    /// body of one without robot_keys).
    template <class A, class Memory>
    std::size_t update(A&&, Memory&) noexcept {
        static_assert(detail::no_time_argument<A, Memory>,
                      "borg body: body_controller::update(memory) takes no time: the connections read their own "
                      "clock (see connection_clock.hpp); tick the executive on body.now()");
        return 0;
    }

    template <class Memory>
    std::size_t update(Memory& memory) noexcept {
        static_assert(N == 1 || Keys::size == N,
                      "borg body: the Pioneers of a body of several write their state under a key prefix each: "
                      "body_controller body{robot_keys<\"left.\", \"right.\">{}, left_conn, right_conn} "
                      "(robot_keys.hpp)");
        std::array<std::size_t, N> before_sips{};
        for (std::size_t i = 0; i != N; ++i) before_sips[i] = units_[i].state().sips;
        const std::size_t sips = update();
        if constexpr (N == 1 || Keys::size == N) write_units(memory, before_sips, std::make_index_sequence<N>{});
        return sips;
    }

private:
    template <class Memory, std::size_t... I>
    void write_units(Memory& memory, const std::array<std::size_t, N>& before_sips, std::index_sequence<I...>) noexcept {
        const seconds now = units_[N - 1].updated_at();  // the last clock reading of the update: no other one
        (write_unit<I>(memory, units_[I].state().sips != before_sips[I], now), ...);
    }

    template <std::size_t I, class Memory>
    void write_unit(Memory& memory, bool new_sip, seconds now) noexcept {
        if constexpr (Keys::size == 0) {
            write_unit_keys<"">(memory, units_[I].state(), new_sip, now);
        } else {
            static constexpr auto prefix = std::get<I>(Keys::prefixes);
            check_robot_keys_declared<I, prefix, typename Memory::schema>();
            write_unit_keys<prefix>(memory, units_[I].state(), new_sip, now);
        }
    }

    template <fixed_string Prefix, class Memory>
    static void write_unit_keys(Memory& memory, const pioneer_state& s, bool new_sip, seconds now) noexcept {
        if (new_sip) {
            write_robot_state<Prefix>(memory, s, now);
        } else {
            write_connection_state<Prefix>(memory, s, now);
        }
    }

    std::array<pioneer_type, N> units_;
    /// What pioneer(i) gives for an i out of range: a unit with no connection (one for all bodies of this type).
    static constinit inline pioneer_type nowhere_{};
};

template <transport Transport, connection_clock Clock, class... Rest>
body_controller(pioneer_connection<Transport, Clock>&, Rest&...) -> body_controller<Transport, 1 + sizeof...(Rest), Clock>;
template <fixed_string... P, transport Transport, connection_clock Clock, class... Rest>
body_controller(robot_keys<P...>, pioneer_connection<Transport, Clock>&, Rest&...)
    -> body_controller<Transport, 1 + sizeof...(Rest), Clock, robot_keys<P...>>;
template <fixed_string... P, transport Transport, connection_clock Clock, class... Rest>
body_controller(robot_keys<P...>, const command_options&, pioneer_connection<Transport, Clock>&, Rest&...)
    -> body_controller<Transport, 1 + sizeof...(Rest), Clock, robot_keys<P...>>;

}  // namespace borg::body
