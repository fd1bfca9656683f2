// borg/body/command_confirmation.hpp - requests whose effect the robot's
// SIPs must show, asked again when it does not show.
//
//   borg::body::command_confirmation confirm;
//   confirm.gripper(gripper_request::close, now);        // when CLOSE is asked for
//   confirm.check(connection.state().sip, now, merger);  // after each SIP: CLOSE asked again if the SIPs
//                                                        // still show the paddles neither closed nor moving
//
// A packet the robot never read (line noise, a checksum that failed on its
// side) is lost without a word: ARCOS acknowledges nothing. Motion set
// points survive that (the keep-alive re-sends them every 0.5 s), but a
// request sent once would not: ENABLE, and a gripper command asked for in a
// behavior's on_start. Their effect is in every SIP, so each is followed
// until the SIPs show it:
// - motors on / off: the SIP's motors flag; asked again every `retry` s
//   while it disagrees (never while the robot reports its e-stop pressed:
//   motors are not enabled behind an operator's back);
// - the paddles (OPEN, CLOSE, STORE, DEPLOY) and the lift (LIFT_UP,
//   LIFT_DOWN, STORE, DEPLOY): the SIP's GRIP_STATE; asked again every
//   `retry` s while the paddles (lift) are neither at the target nor moving.
//   Robots whose SIPs carry no GRIP_STATE confirm nothing: the request is
//   sent once, as before.
// A request is asked again at most `max_retries` times; each time is
// counted (retries()). Stops (GRIPPER_STOP, LIFT_STOP, HALT) need no
// confirmation. Nothing allocates.
#pragma once

#include <cstdint>

#include "borg/body/arcos/sip.hpp"
#include "borg/body/pioneer_commands.hpp"
#include "borg/time.hpp"

namespace borg::body {

class command_confirmation {
public:
    struct options {
        seconds retry = 0.6;  // a request whose effect did not show is asked again this long after
        int max_retries = 5;
    };

    constexpr command_confirmation() noexcept = default;
    constexpr explicit command_confirmation(const options& o) noexcept : opt_(o) {}

    /// ENABLE `on` was asked for at `now`.
    void motors(bool on, seconds now) noexcept { motors_ = {true, on, now, 0}; }
    /// A gripper command was asked for at `now`.
    void gripper(gripper_request g, seconds now) noexcept {
        switch (g) {
            case gripper_request::open: paddles_ = {true, true, now, 0}; return;
            case gripper_request::close: paddles_ = {true, false, now, 0}; return;
            case gripper_request::lift_up: lift_ = {true, true, now, 0}; return;
            case gripper_request::lift_down: lift_ = {true, false, now, 0}; return;
            case gripper_request::store:
                paddles_ = {true, false, now, 0};
                lift_ = {true, true, now, 0};
                return;
            case gripper_request::deploy:
                paddles_ = {true, true, now, 0};
                lift_ = {true, false, now, 0};
                return;
            case gripper_request::stop: paddles_.pending = false; return;
            case gripper_request::lift_stop: lift_.pending = false; return;
            case gripper_request::halt:
                paddles_.pending = false;
                lift_.pending = false;
                return;
        }
    }
    /// Follows what pioneer.act(a) asked for.
    void requested(pioneer_action a, seconds now) noexcept {
        switch (a) {
            case pioneer_action::motors_on: motors(true, now); return;
            case pioneer_action::motors_off: motors(false, now); return;
            case pioneer_action::gripper_open: gripper(gripper_request::open, now); return;
            case pioneer_action::gripper_close: gripper(gripper_request::close, now); return;
            case pioneer_action::gripper_stop: gripper(gripper_request::stop, now); return;
            case pioneer_action::lift_up: gripper(gripper_request::lift_up, now); return;
            case pioneer_action::lift_down: gripper(gripper_request::lift_down, now); return;
            case pioneer_action::lift_stop: gripper(gripper_request::lift_stop, now); return;
            case pioneer_action::gripper_store: gripper(gripper_request::store, now); return;
            case pioneer_action::gripper_deploy: gripper(gripper_request::deploy, now); return;
            case pioneer_action::gripper_halt: gripper(gripper_request::halt, now); return;
            default: return;
        }
    }
    /// Nothing is followed any more (a new session: its requests start over).
    void forget() noexcept { motors_.pending = paddles_.pending = lift_.pending = false; }

    /// After a SIP: what it shows confirms requests; one not confirmed
    /// within `retry` s is asked of `merger` again.
    void check(const arcos::robot_state& sip, seconds now, command_merger& merger) noexcept {
        if (motors_.pending) {
            if (sip.motors_enabled == motors_.target) {
                motors_.pending = false;
            } else if (!(motors_.target && sip.estop) && due(motors_, now)) {
                merger.enable_motors(motors_.target);
            }
        }
        if (!sip.has(arcos::sip_tail::grip_state)) {
            paddles_.pending = lift_.pending = false;  // nothing to confirm with
            return;
        }
        if (paddles_.pending) {
            const auto p = sip.paddles;
            const auto goal = paddles_.target ? arcos::paddle_state::open : arcos::paddle_state::closed;
            if (p == goal) {
                paddles_.pending = false;
            } else if (p != arcos::paddle_state::moving && due(paddles_, now)) {
                merger.gripper(paddles_.target ? gripper_request::open : gripper_request::close);
            }
        }
        if (lift_.pending) {
            const auto l = sip.lift;
            const auto goal = lift_.target ? arcos::lift_state::up : arcos::lift_state::down;
            if (l == goal) {
                lift_.pending = false;
            } else if (l != arcos::lift_state::moving && due(lift_, now)) {
                merger.gripper(lift_.target ? gripper_request::lift_up : gripper_request::lift_down);
            }
        }
    }

    /// Requests asked again since construction.
    [[nodiscard]] std::uint32_t retries() const noexcept { return retries_; }
    [[nodiscard]] bool pending() const noexcept { return motors_.pending || paddles_.pending || lift_.pending; }

private:
    struct followed {
        bool pending = false;
        bool target = false;  // motors on / paddles open / lift up
        seconds since = 0;    // asked for (or asked again) at
        int retries = 0;
    };

    /// Whether to ask again now (and counts it); gives up after max_retries.
    bool due(followed& f, seconds now) noexcept {
        if (now - f.since < opt_.retry) return false;
        if (f.retries >= opt_.max_retries) {
            f.pending = false;
            return false;
        }
        ++f.retries;
        ++retries_;
        f.since = now;
        return true;
    }

    options opt_{};
    followed motors_{};
    followed paddles_{};
    followed lift_{};
    std::uint32_t retries_ = 0;
};

}  // namespace borg::body
