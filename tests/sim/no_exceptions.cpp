// The simulator's core (world, robot, server, in-process link) builds with
// -fno-exceptions -fno-rtti, and a whole session on simulated time (world
// text parsed, handshake, OPEN, CONFIG, driving, turning, the gripper, the
// watchdog, CLOSE, a second session, the line-noise corruptor) runs without
// one heap allocation.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <new>

#include "borg/body/arcos/commands.hpp"
#include "borg/body/arcos/decoder.hpp"
#include "borg/body/arcos/sip.hpp"
#include "borg/sim/link.hpp"
#include "borg/sim/noise.hpp"
#include "borg/sim/robot.hpp"
#include "borg/sim/server.hpp"
#include "borg/sim/world.hpp"

#ifdef BORG_COUNT_ALLOCATIONS
#include "counting_allocator.hpp"
#endif

namespace arcos = borg::body::arcos;
namespace sim = borg::sim;

namespace {

int failures = 0;

void expect(bool ok, const char* what) {
    if (!ok) {
        std::fprintf(stderr, "sim no_exceptions: failed: %s\n", what);
        ++failures;
    }
}

constexpr const char* world_text =
    "name test\nstart 0 0 0\nwall 4 -3 4 3\nbox -2 -2 -1 -1\nlocation living room 1 1\nobject cup 0.6 0\n";

// Static storage: nothing here lives on the heap, and the stack stays small.
sim::world world;
sim::robot* bot;
sim::arcos_server* server;
sim::in_process* channel;
arcos::decoder decoder{arcos::client_packet_types()};
arcos::robot_state state;
std::size_t sips = 0;
double now = 0;

void send(const arcos::packet& p) { channel->client().write(p.wire().data(), p.wire().size()); }

void run(double seconds, bool pulse = true) {
    for (int i = 0; i != static_cast<int>(seconds / 0.01 + 0.5); ++i) {
        channel->step(0.01);
        now += 0.01;
        std::uint8_t buf[512];
        for (std::size_t n; (n = channel->client().read(buf, sizeof buf)) != 0;) {
            decoder.feed(arcos::byte_span{buf, n}, now, [](arcos::packet_view p) {
                if (arcos::is_sip_type(p.type()) && arcos::decode_sip(p, arcos::p3dx_sh, state) == arcos::sip_status::ok) {
                    ++sips;
                }
            });
        }
        if (pulse && i % 50 == 49) send(arcos::cmd::pulse());
    }
}

void session() {
    send(arcos::cmd::sync0());
    run(0.05);
    send(arcos::cmd::sync1());
    run(0.05);
    send(arcos::cmd::sync2());
    run(0.05);
    send(arcos::command_packet(arcos::command::open, 1));
    send(arcos::cmd::config());
    send(arcos::cmd::batteryinfo(1));
    send(arcos::cmd::enable(true));
    send(arcos::cmd::gripper(arcos::gripper_command::close));
    send(arcos::cmd::vel(400));
    run(3);
    send(arcos::cmd::head(90));
    run(3);
    send(arcos::cmd::vel2(-100, 100));
    run(2);
    send(arcos::cmd::move(-500));
    run(4);
    run(3, false);  // the watchdog stops it
    send(arcos::cmd::gripper(arcos::gripper_command::open));
    send(arcos::command_packet(arcos::command::griprequest, 2));
    run(2);
    send(arcos::command_packet(arcos::command::close, 1));
    run(0.5);
}

}  // namespace

int main() {
    expect(sim::parse_world(world_text, world).ok(), "the world text parses");
    static sim::robot the_bot{world};
    static sim::arcos_server the_server{the_bot};
    static sim::in_process the_link{the_server};
    bot = &the_bot;
    server = &the_server;
    channel = &the_link;
#ifdef BORG_COUNT_ALLOCATIONS
    expect(borg_test::counting_works(), "the allocation counter counts");
    const std::size_t before = borg_test::allocations();
#endif
    expect(sim::parse_world(world_text, world).ok(), "the world text parses again");
    session();
    expect(sips > 150, "SIPs arrived");
    expect(state.motors_enabled, "the motors were enabled");
    expect(server->state() == sim::server_state::sync0, "CLOSE ended the session");
    session();
    expect(sips > 300, "a second session");
    {
        // The line-noise corruptor (pioneer-sim --noise) on the same terms.
        sim::byte_noise noise{0.5, 3};
        std::uint8_t bytes[256]{};
        noise.apply(bytes, sizeof bytes);
        expect(noise.corrupted() > 64 && noise.corrupted() < 192, "byte_noise replaced about half the bytes");
    }
#ifdef BORG_COUNT_ALLOCATIONS
    if (borg_test::allocations() != before) {
        std::fprintf(stderr, "sim no_exceptions: %zu heap allocations during the sessions\n", borg_test::allocations() - before);
        ++failures;
    }
#endif
    if (failures == 0) std::printf("sim no_exceptions: %zu SIPs, no allocation, no exception\n", sips);
    return failures == 0 ? 0 : 1;
}
