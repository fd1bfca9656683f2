// Helpers for the client tests: the simulated Pioneer behind an in-process
// link on simulated time, a record of every command the simulated robot
// received, and an endpoint that can silence the robot's output.
#pragma once

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "borg/body/arcos/commands.hpp"
#include "borg/body/in_process_link.hpp"
#include "borg/body/pioneer_connection.hpp"
#include "borg/sim/link.hpp"
#include "borg/sim/robot.hpp"
#include "borg/sim/server.hpp"
#include "borg/sim/world.hpp"

namespace client_test {

namespace arcos = borg::body::arcos;
namespace body = borg::body;
namespace sim = borg::sim;

/// A command the simulated robot received, with the server's time.
struct received {
    std::uint8_t number = 0;
    bool has_int = false;
    std::int16_t value = 0;
    double at = 0;
    sim::server_state state = sim::server_state::sync0;
};

/// Records every command into a vector (the server's observer).
struct command_log {
    std::vector<received> all;
    static void observe(void* self, const arcos::client_command& c, sim::server_state at) {
        auto* log = static_cast<command_log*>(self);
        log->all.push_back({c.number, c.has_int, c.value, log->server ? log->server->now() : 0.0, at});
    }
    const sim::arcos_server* server = nullptr;
    /// The commands with this number received in the session (state ready or open), from index `from`.
    std::vector<received> of(arcos::command c, std::size_t from = 0) const {
        std::vector<received> out;
        for (std::size_t i = from; i < all.size(); ++i) {
            const auto& r = all[i];
            if (r.number == static_cast<std::uint8_t>(c) &&
                (r.state == sim::server_state::open || r.state == sim::server_state::ready))
                out.push_back(r);
        }
        return out;
    }
    std::size_t count(arcos::command c, std::size_t from = 0) const { return of(c, from).size(); }
};

/// The client end of the in-process link, whose robot-to-client bytes can
// be dropped (`mute`), as when a cable's receive line breaks, and whose
// client-to-robot bytes can be lost (`deaf`), as on a noisy line.
class gated_endpoint {
public:
    explicit gated_endpoint(sim::link_endpoint<8192>& end) noexcept : end_(&end) {}
    std::size_t write(const std::uint8_t* data, std::size_t n) noexcept { return deaf ? n : end_->write(data, n); }
    std::size_t read(std::uint8_t* out, std::size_t n) noexcept {
        const std::size_t got = end_->read(out, n);
        return mute ? 0 : got;
    }
    bool mute = false;
    bool deaf = false;  // the client's bytes are lost on the way (taken, never delivered)

private:
    sim::link_endpoint<8192>* end_;
};

using link_transport = body::in_process_link<gated_endpoint>;
using connection = body::pioneer_connection<link_transport, body::manual_clock>;

/// An empty world, the robot, the server, the link and a client
/// connection over it, on simulated time (t, stepped by step()).
struct sim_rig {
    sim::world world{};
    sim::robot bot;
    sim::arcos_server server;
    sim::in_process link;
    gated_endpoint gate;
    connection conn;
    command_log log;
    double t = 100.0;  // the client's clock (conn reads it); any origin works

    explicit sim_rig(const body::connection_options& o = {}, const sim::server_options& so = {})
        : bot(world), server(bot, so), link(server), gate(link.client()), conn(link_transport{gate}, body::manual_clock{&t}, o) {
        log.server = &server;
        server.set_observer(&command_log::observe, &log);
    }
    /// A rig whose connection reads `clock` (several rigs on one clock):
    /// step() and connect() advance the rig's own t, which this one does
    /// not read, so step each rig's link and advance `clock` yourself.
    explicit sim_rig(double& clock, const body::connection_options& o = {}, const sim::server_options& so = {})
        : bot(world), server(bot, so), link(server), gate(link.client()), conn(link_transport{gate}, body::manual_clock{&clock}, o) {
        log.server = &server;
        server.set_observer(&command_log::observe, &log);
    }

    /// dt of simulated time for both sides.
    void step(double dt = 0.01) {
        link.step(dt);
        t += dt;
    }
    /// The handshake on simulated time.
    bool connect() {
        return conn.connect([this] { step(); });
    }
};

/// Seconds since `start` on the steady clock.
inline double elapsed_since(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace client_test
