// The ARCOS headers build with -fno-exceptions -fno-rtti, and a session's
// worth of packets (commands, the handshake, SIPs through the decoder into
// the odometry, CONFIG) runs without one heap allocation.
#include <cstddef>
#include <cstdio>
#include <cstdlib>
#include <new>

#include "borg/body/arcos/commands.hpp"
#include "borg/body/arcos/config_packet.hpp"
#include "borg/body/arcos/decoder.hpp"
#include "borg/body/arcos/identity.hpp"
#include "borg/body/arcos/odometry.hpp"
#include "borg/body/arcos/packet.hpp"
#include "borg/body/arcos/robot_params.hpp"
#include "borg/body/arcos/sip.hpp"
#include "borg/body/arcos/sip_encoder.hpp"

#ifdef BORG_COUNT_ALLOCATIONS
#include "counting_allocator.hpp"
#endif

namespace arcos = borg::body::arcos;

namespace {

int failures = 0;

void expect(bool ok, const char* what) {
    if (!ok) {
        std::fprintf(stderr, "no_exceptions: failed: %s\n", what);
        ++failures;
    }
}

/// One SIP cycle of a simulated p3dx-sh, through the wire to the client.
struct session {
    arcos::decoder client{arcos::client_packet_types()};
    arcos::decoder server;
    arcos::robot_state state;
    arcos::odometry odo;
    std::size_t sips = 0;
    std::size_t commands = 0;
    int last_vel = 0;

    void run(int cycles) {
        const auto& p = arcos::p3dx_sh;
        // Handshake.
        const arcos::packet hello[] = {arcos::cmd::sync0(), arcos::cmd::sync1(), arcos::cmd::sync2()};
        for (const auto& h : hello) server.feed(h.wire(), 0.0, [&](arcos::packet_view v) { (void)v; ++commands; });
        const auto reply = arcos::encode_sync2_reply("borg", "p3dx-sh");
        expect(reply.has_value(), "SYNC2 reply");
        client.feed(reply->wire(), 0.0, [&](arcos::packet_view v) {
            const auto who = arcos::parse_sync2_reply(v);
            expect(who && arcos::find_params(who->subclass) == &arcos::p3dx_sh, "SYNC2 reply read");
        });
        const auto config = arcos::encode_config(arcos::robot_config{});
        expect(config.has_value(), "CONFIG");
        client.feed(config->wire(), 0.0, [&](arcos::packet_view v) {
            expect(arcos::parse_config(v).has_value(), "CONFIG read");
        });

        arcos::robot_report r;
        r.motors_enabled = true;
        r.sonar_arrays = 0x0F;
        arcos::sonar_out sonar[16];
        double x = 0.1, th = 0;
        for (int c = 0; c != cycles; ++c) {
            const double t = c * 0.1;
            const arcos::packet cmds[] = {arcos::cmd::vel(400), arcos::cmd::rvel(-5), arcos::cmd::vel2(-100, 200),
                                          arcos::cmd::pulse()};
            for (const auto& cmd : cmds) {
                server.feed(cmd.wire(), t, [&](arcos::packet_view v) {
                    const auto pc = arcos::parse_command(v);
                    if (pc.is(arcos::command::vel)) last_vel = pc.value;
                    ++commands;
                });
            }
            x += 0.04;
            th -= 0.5 * 3.14159265 / 180.0;
            r.x = x;
            r.th = th;
            arcos::set_motion(r, 0.4, -5 * 3.14159265 / 180.0, p);
            for (std::uint8_t i = 0; i != 16; ++i) sonar[i] = {i, 1.0 + 0.1 * i};
            const auto sip = arcos::encode_sip(r, p, sonar);
            client.feed(sip.pkt.wire(), t, [&](arcos::packet_view v) {
                if (arcos::decode_sip(v, p, state) == arcos::sip_status::ok) {
                    odo.update(state, p);
                    ++sips;
                }
            });
        }
        expect(odo.current().x > x - 0.002 && odo.current().x < x + 0.002, "odometry follows");
    }
};

session the_session;  // static storage: nothing on the heap

}  // namespace

int main() {
#ifdef BORG_COUNT_ALLOCATIONS
    expect(borg_test::counting_works(), "the allocation counter counts");
    const std::size_t before = borg_test::allocations();
#endif
    the_session.run(2000);  // 200 s of SIPs: XPOS wraps at 32.768 m
#ifdef BORG_COUNT_ALLOCATIONS
    expect(borg_test::allocations() == before, "no heap allocation");
#endif
    expect(the_session.sips == 2000, "every SIP decoded");
    expect(the_session.commands == 3 + 4 * 2000, "every command read");
    expect(the_session.last_vel == 400, "VEL read");
    expect(the_session.client.stats().dropped() == 0 && the_session.server.stats().dropped() == 0, "nothing dropped");
    expect(the_session.state.sonar[15].fresh, "sonar read");
    return failures == 0 ? 0 : 1;
}
