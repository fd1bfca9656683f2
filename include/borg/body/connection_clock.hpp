// borg/body/connection_clock.hpp - the one clock a Pioneer connection runs on.
//
//   borg::body::pioneer_connection robot{std::move(*tcp)};           // the steady clock (seconds since boot)
//   double t = 0;                                                    // simulated time, stepped by a test
//   borg::body::pioneer_connection sim{link, borg::body::manual_clock{&t}};
//   exec.tick(robot.now());                                          // the behaviors on the robot's clock
//
// A connection owns its clock: connect(), update() and every timer of the
// link (SYNC replies, the SIP watch, reconnecting) read it, and nothing
// takes a time from outside, so a session cannot be driven on two time
// bases. A clock is any copyable callable that returns seconds on one
// monotonic base; now() hands the same time to whatever else must agree
// with the robot's state (the executive's tick, memory time stamps).
#pragma once

#include <chrono>
#include <concepts>

#include "borg/time.hpp"

namespace borg::body {

/// A callable giving the time in seconds on one monotonic base.
template <class C>
concept connection_clock = std::copy_constructible<C> && requires(const C& c) {
    { c() } -> std::convertible_to<seconds>;
};

/// A monotonic clock in seconds (std::chrono::steady_clock): the default.
struct steady_clock_seconds {
    [[nodiscard]] seconds operator()() const noexcept {
        return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
    }
};

/// Reads a time the caller advances (simulated time); the variable must
/// outlive the clock.
struct manual_clock {
    const seconds* time = nullptr;
    [[nodiscard]] seconds operator()() const noexcept { return *time; }
};

static_assert(connection_clock<steady_clock_seconds>);
static_assert(connection_clock<manual_clock>);

}  // namespace borg::body
