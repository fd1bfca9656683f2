// The fault injector (server_options::fault, pioneer-sim --cut-mid-sip and
// --cut-after-command): the server byte by byte on simulated time, compared
// with a twin server without the fault, and fd_session over a socketpair on
// injected time (the half SIP reaches the client, then the end of stream).
#include <fcntl.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <array>
#include <chrono>
#include <memory>
#include <string>
#include <vector>

#include <doctest/doctest.h>

#include "borg/body/arcos/commands.hpp"
#include "borg/body/arcos/decoder.hpp"
#include "borg/body/arcos/sip.hpp"
#include "borg/sim/fd_session.hpp"
#include "borg/sim/robot.hpp"
#include "borg/sim/server.hpp"
#include "borg/sim/world.hpp"
#include "sim_test_util.hpp"

namespace {

namespace sim = borg::sim;
namespace arcos = borg::body::arcos;
using sim_test::bytes;
using sim_test::drain;
using sim_test::to_hex;

/// A robot and its server on simulated time.
struct served {
    sim::world world;
    sim::robot bot{world};
    sim::arcos_server server;
    explicit served(const sim::server_options& o = {}) : server(bot, o) {}
    void send(const arcos::packet& p) { server.receive(p.wire()); }
    /// The handshake and OPEN; returns what the server answered.
    bytes connect() {
        send(arcos::cmd::sync0());
        send(arcos::cmd::sync1());
        send(arcos::cmd::sync2());
        send(arcos::command_packet(arcos::command::open, 1));
        return drain(server);
    }
    /// `seconds` pass in steps of 10 ms; returns what was queued meanwhile.
    bytes run(double seconds) {
        bytes out;
        for (int i = 0; i != static_cast<int>(seconds / 0.01 + 0.5); ++i) {
            server.step(0.01);
            const bytes b = drain(server);
            out.insert(out.end(), b.begin(), b.end());
        }
        return out;
    }
};

/// The packets in a byte stream, each as its wire bytes.
std::vector<bytes> packets_of(const bytes& stream) {
    std::vector<bytes> out;
    arcos::decoder d{arcos::client_packet_types()};
    d.feed(arcos::byte_span{stream.data(), stream.size()}, 0.0,
           [&](arcos::packet_view p) { out.emplace_back(p.wire().begin(), p.wire().end()); });
    return out;
}

sim::server_options cut_sip(std::uint32_t k) {
    sim::server_options o;
    o.fault.cut_mid_sip = k;
    return o;
}

sim::server_options cut_command(std::string_view name, std::uint32_t n = 1) {
    sim::server_options o;
    o.fault.cut_after_command = name;
    o.fault.cut_after_count = n;
    return o;
}

}  // namespace

TEST_CASE("faults: the command names are --log-commands' names") {
    CHECK(sim::command_name(0, sim::server_state::sync0) == "SYNC0");
    CHECK(sim::command_name(2, sim::server_state::sync2) == "SYNC2");
    CHECK(sim::command_name(0, sim::server_state::open) == "PULSE");
    CHECK(sim::command_name(1, sim::server_state::ready) == "OPEN");
    CHECK(sim::command_name(33, sim::server_state::open) == "GRIPPER");
    CHECK(sim::command_name(200, sim::server_state::open).empty());
    CHECK(sim::is_command_name("GRIPPER"));
    CHECK(sim::is_command_name("SYNC2"));
    CHECK(sim::is_command_name("VEL"));
    CHECK_FALSE(sim::is_command_name("GRIPPR"));
    CHECK_FALSE(sim::is_command_name("gripper"));  // the program upper-cases; the server takes the name as given
    CHECK_FALSE(sim::is_command_name(""));
}

TEST_CASE("faults: cut mid-SIP K: SIPs 1 to K-1 whole, the first half of SIP K, then nothing") {
    static served clean;       // large: off the stack
    static served faulty{cut_sip(3)};
    const bytes hello_clean = clean.connect();
    const bytes hello_faulty = faulty.connect();
    CHECK(hello_clean == hello_faulty);  // the handshake is untouched
    CHECK((faulty.server.take_events() & sim::server_event::opened) != 0);

    const bytes want = clean.run(0.55);  // 5 SIPs
    const bytes got = faulty.run(0.55);
    const std::vector<bytes> sips = packets_of(want);
    REQUIRE(sips.size() >= 4);
    bytes expected;
    for (int i = 0; i != 2; ++i) expected.insert(expected.end(), sips[i].begin(), sips[i].end());
    expected.insert(expected.end(), sips[2].begin(), sips[2].begin() + static_cast<long>(sips[2].size() / 2));
    CHECK(to_hex(got) == to_hex(expected));
    CHECK(packets_of(got).size() == 2);  // the third never completes

    const std::uint32_t events = faulty.server.take_events();
    CHECK((events & sim::server_event::link_cut) != 0);
    REQUIRE(faulty.server.link_cut());
    const sim::cut_report& c = faulty.server.cut();
    CHECK(c.what == sim::cut_report::kind::mid_sip);
    CHECK(c.sip == 3);
    CHECK(c.sips_before == 2);
    CHECK(c.sip_bytes == sips[2].size());
    CHECK(c.bytes_queued == sips[2].size() / 2);
    CHECK(c.at_ns == doctest::Approx(0.3e9).epsilon(0.05));
    CHECK(faulty.server.stats().sips == 2);  // the cut one is not a SIP sent

    // After the cut: nothing is read, nothing is queued, not even a CONFIG reply.
    const auto packets = faulty.server.stats().packets;
    faulty.send(arcos::cmd::config());
    CHECK(faulty.run(0.5).empty());
    CHECK(faulty.server.pending() == 0);
    CHECK(faulty.server.stats().packets == packets);

    // The next session counts from 1 again.
    faulty.server.disconnect();
    CHECK_FALSE(faulty.server.link_cut());
    CHECK_FALSE(faulty.connect().empty());
    const bytes again = faulty.run(0.55);
    CHECK(packets_of(again).size() == 2);
    CHECK(faulty.server.link_cut());
    CHECK(faulty.server.cut().sip == 3);
}

TEST_CASE("faults: cut after the N-th GRIPPER: what was queued before stays, nothing after") {
    static served s{cut_command("GRIPPER", 2)};
    s.connect();
    s.send(arcos::cmd::enable(true));
    s.run(0.25);
    s.send(arcos::cmd::gripper(arcos::gripper_command::open));  // the first: no cut
    s.send(arcos::cmd::config());
    const bytes before = s.run(0.25);
    CHECK_FALSE(s.server.link_cut());
    bool config_seen = false;
    for (const auto& p : packets_of(before)) config_seen = config_seen || p[3] == arcos::config_packet_type;
    CHECK(config_seen);

    // A SIP queued but not taken yet, then the second GRIPPER and a CONFIG in one piece.
    for (int i = 0; i != 10 && s.server.pending() == 0; ++i) s.server.step(0.01);
    const std::size_t queued = s.server.pending();
    CHECK(queued > 0);
    bytes piece;
    for (const auto& p : {arcos::cmd::gripper(arcos::gripper_command::close), arcos::cmd::config()})
        piece.insert(piece.end(), p.wire().begin(), p.wire().end());
    s.server.receive({piece.data(), piece.size()});
    REQUIRE(s.server.link_cut());
    CHECK(s.server.pending() == queued);  // no CONFIG reply
    const sim::cut_report& c = s.server.cut();
    CHECK(c.what == sim::cut_report::kind::after_command);
    CHECK(c.command == "GRIPPER");
    CHECK(c.receipts == 2);
    CHECK(c.has_value);
    CHECK(c.value == static_cast<int>(arcos::gripper_command::close));
    CHECK((s.server.take_events() & sim::server_event::link_cut) != 0);
    for (int i = 0; i != 50; ++i) s.server.step(0.01);
    CHECK(s.server.pending() == queued);  // no SIP after the cut
}

TEST_CASE("faults: cut after SYNC2: the handshake gets no reply") {
    static served s{cut_command("SYNC2")};
    s.send(arcos::cmd::sync0());
    s.send(arcos::cmd::sync1());
    const bytes echoes = drain(s.server);
    CHECK(packets_of(echoes).size() == 2);
    s.send(arcos::cmd::sync2());
    CHECK(s.server.link_cut());
    CHECK(s.server.pending() == 0);
    CHECK(s.server.cut().command == "SYNC2");
    CHECK(s.server.cut().receipts == 1);
    CHECK(s.run(0.5).empty());
}

TEST_CASE("faults: a name that is not a command's, or a count of 0, never cuts") {
    for (const auto& o : {cut_command("GRIPPR"), cut_command("GRIPPER", 0), cut_command("")}) {
        const auto s = std::make_unique<served>(o);
        s->connect();
        s->send(arcos::cmd::gripper(arcos::gripper_command::open));
        s->send(arcos::cmd::gripper(arcos::gripper_command::close));
        CHECK(packets_of(s->run(0.35)).size() == 3);
        CHECK_FALSE(s->server.link_cut());
    }
}

TEST_CASE("faults: fd_session sends the half SIP, closes the socket and says what it cut") {
    static served s{cut_sip(2)};
    sim::session_options so;
    so.handshake_timeout = 0;
    so.idle_timeout = 0;
    so.output_timeout = 0;
    sim::fd_session session{s.server, so};
    std::vector<std::string> log;
    session.set_log([&](std::string_view line) { log.emplace_back(line); });

    std::array<int, 2> fds{};
    REQUIRE(::socketpair(AF_UNIX, SOCK_STREAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0, fds.data()) == 0);
    const int client = fds[1];
    auto t = sim::fd_session::clock::time_point{} + std::chrono::seconds(100);
    session.advance(t);
    session.attach(fds[0], sim::fd_kind::socket, "socketpair");
    for (const auto& p : {arcos::cmd::sync0(), arcos::cmd::sync1(), arcos::cmd::sync2(),
                          arcos::command_packet(arcos::command::open, 1)}) {
        REQUIRE(::send(client, p.wire().data(), p.wire().size(), MSG_NOSIGNAL) == static_cast<ssize_t>(p.wire().size()));
    }
    // Turns of 10 ms of injected time until the session lets go of the client (bounded).
    for (int turn = 0; turn != 100 && session.attached(); ++turn) {
        t += std::chrono::milliseconds(10);
        session.advance(t);
        session.on_poll(POLLIN);
        session.finish_turn();
    }
    CHECK_FALSE(session.attached());
    CHECK(session.link_cuts() == 1);
    CHECK(session.last_cut().sip == 2);

    // What the client reads: the three handshake replies, SIP 1, half of SIP 2, then the end of the stream.
    bytes got;
    bool eof = false;
    for (int i = 0; i != 100 && !eof; ++i) {
        pollfd p{client, POLLIN, 0};
        REQUIRE(::poll(&p, 1, 1000) == 1);
        std::array<std::uint8_t, 512> buf{};
        const ssize_t n = ::recv(client, buf.data(), buf.size(), 0);
        REQUIRE(n >= 0);
        eof = n == 0;
        got.insert(got.end(), buf.begin(), buf.begin() + n);
    }
    ::close(client);
    CHECK(eof);
    const std::vector<bytes> packets = packets_of(got);
    REQUIRE(packets.size() == 4);  // SYNC0, SYNC1, SYNC2 replies, SIP 1
    CHECK(arcos::is_sip_type(packets[3][3]));
    std::size_t whole = 0;
    for (const auto& p : packets) whole += p.size();
    const sim::cut_report& c = session.last_cut();
    REQUIRE(got.size() == whole + c.bytes_queued);
    CHECK(c.bytes_queued == c.sip_bytes / 2);
    CHECK(got[whole] == 0xFA);  // the cut SIP's header
    CHECK(got[whole + 1] == 0xFB);

    bool said = false;
    for (const auto& line : log) {
        said = said || line.find("fault: cut the link mid-SIP 2: its first " + std::to_string(c.bytes_queued) + " of " +
                                 std::to_string(c.sip_bytes) + " bytes sent") != std::string::npos;
    }
    CHECK(said);
    CHECK_FALSE(s.server.link_cut());  // the session's end started the next one clean
}
