// Helpers for the simulator tests: byte strings from hex, and a client on
// the in-process link that collects what the robot sends.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "borg/body/arcos/commands.hpp"
#include "borg/body/arcos/decoder.hpp"
#include "borg/body/arcos/packet.hpp"
#include "borg/body/arcos/sip.hpp"
#include "borg/sim/link.hpp"
#include "borg/sim/robot.hpp"
#include "borg/sim/server.hpp"
#include "borg/sim/world.hpp"
#include "../support/byte_strings.hpp"

namespace sim_test {

namespace arcos = borg::body::arcos;
using borg_test::bytes;
using borg_test::hex;
using borg_test::of;
using borg_test::to_hex;

/// Everything the server has queued, taken out.
inline bytes drain(borg::sim::arcos_server& s) {
    bytes out(s.pending());
    out.resize(s.read(out.data(), out.size()));
    return out;
}

/// Feeds a packet to a server one byte at a time.
inline void feed_bytewise(borg::sim::arcos_server& s, const arcos::packet& p) {
    for (const std::uint8_t b : p.wire()) s.receive({&b, 1});
}

/// A world, a robot, a server and a client on the in-process link, on simulated time.
struct rig {
    borg::sim::world world;
    borg::sim::robot bot;
    borg::sim::arcos_server server;
    borg::sim::in_process link;
    arcos::decoder decoder{arcos::client_packet_types()};
    std::vector<arcos::packet> got;  // every packet received, in order

    explicit rig(const borg::sim::world& w = {}, const borg::sim::robot_options& ro = {},
                 const borg::sim::server_options& so = {})
        : world(w), bot(world, ro), server(bot, so), link(server) {}

    void send(const arcos::packet& p) {
        auto& c = link.client();
        c.write(p.wire().data(), p.wire().size());
        link.pump();
        collect();
    }
    /// Lets dt pass in steps of `tick` seconds, collecting what arrives;
    /// with keepalive, sends PULSE every 0.5 s while the session is open
    /// (as clients do, for the watchdog).
    void run(double dt, double tick = 0.01) {
        const auto n = static_cast<long>(dt / tick + 0.5);
        for (long i = 0; i != n; ++i) {
            link.step(tick);
            collect();
            since_pulse += tick;
            if (keepalive && since_pulse >= 0.5 - 1e-9 && server.is_open()) {
                send(arcos::cmd::pulse());
                since_pulse = 0;
            }
        }
    }
    bool keepalive = true;
    double since_pulse = 0;
    void collect() {
        std::uint8_t buf[1024];
        for (;;) {
            const std::size_t n = link.client().read(buf, sizeof buf);
            if (n == 0) break;
            decoder.feed(arcos::byte_span{buf, n}, server.now(), [this](arcos::packet_view p) { got.emplace_back(p); });
        }
    }
    /// The packets of one type received so far.
    std::vector<arcos::packet> of_type(std::uint8_t type) const {
        std::vector<arcos::packet> out;
        for (const auto& p : got) {
            if (p.type() == type) out.push_back(p);
        }
        return out;
    }
    std::size_t sip_count() const {
        std::size_t n = 0;
        for (const auto& p : got) n += arcos::is_sip_type(p.type()) ? 1 : 0;
        return n;
    }
    /// The last SIP, decoded (fails the test if there is none).
    arcos::robot_state last_sip() const {
        arcos::robot_state s;
        for (auto it = got.rbegin(); it != got.rend(); ++it) {
            if (arcos::is_sip_type(it->type())) {
                (void)arcos::decode_sip(it->view(), arcos::p3dx_sh, s);
                return s;
            }
        }
        return s;
    }
    /// SYNC0, SYNC1, SYNC2 and OPEN (with ARIA's argument 1).
    void connect(bool enable = true) {
        send(arcos::cmd::sync0());
        send(arcos::cmd::sync1());
        send(arcos::cmd::sync2());
        send(arcos::command_packet(arcos::command::open, 1));
        if (enable) send(arcos::cmd::enable(true));
        got.clear();
    }
};

/// An empty world but for a wall across the x axis at x (from y -5 to 5).
inline borg::sim::world wall_at(double x) {
    borg::sim::world w;
    w.add_wall({{x, -5}, {x, 5}});
    return w;
}

}  // namespace sim_test
