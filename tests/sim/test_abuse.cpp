// The TCP server under abuse, in real time on loopback: a client that
// connects and says nothing, one that sends its handshake a byte a second,
// one that stops sending packets in a session, one that never reads (a
// small receive buffer), a flood of random bytes while SIPs are read, a
// frozen process (a clock that jumps), and line noise. Each client that
// abuses the slot is dropped by its timeout and a proper client is served
// within that timeout + 1 s; each episode is logged once. Every wait is
// bounded.
#include <sys/socket.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <memory>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include <doctest/doctest.h>

#include "borg/body/arcos/commands.hpp"
#include "borg/body/arcos/sip.hpp"
#include "borg/sim/tcp_server.hpp"
#include "tcp_test_util.hpp"

using namespace tcp_test;

namespace {

sim::tcp_options quick(double handshake, double idle, double output) {
    sim::tcp_options o{"127.0.0.1", 0, false};
    o.session.handshake_timeout = handshake;
    o.session.idle_timeout = idle;
    o.session.output_timeout = output;
    return o;
}

/// The number in "... in 1.2 s; ..." of a log line (-1 if none).
double seconds_in(const std::string& line) {
    const auto at = line.rfind(" in ");
    if (at == std::string::npos) return -1;
    return std::strtod(line.c_str() + at + 4, nullptr);
}

}  // namespace

TEST_CASE("abuse: a client that connects and never sends is dropped after the handshake timeout") {
    constexpr double timeout = 1.0;
    auto s = std::make_unique<served>(quick(timeout, 10, 3));
    REQUIRE(s->start());
    tcp_client silent;
    REQUIRE(silent.connect(s->tcp.port()));
    const auto t0 = clock_type::now();

    tcp_client proper;
    const auto waited = connect_when_free(proper, s->tcp.port(), timeout + 3.0);
    REQUIRE(waited);
    const double served_after = since(t0);
    MESSAGE("proper client served ", served_after, " s after the silent one connected");
    CHECK(served_after < timeout + 1.0);
    CHECK(served_after >= timeout - 0.05);  // not before the silent one's time was up
    CHECK(silent.wait_hang_up(1.0));

    s->join();
    CHECK(s->count("no session opened by 127.0.0.1:") == 1);
    CHECK(s->count("(0 bytes received, handshake at sync0); client dropped") == 1);
    CHECK(s->lines() - s->count("refused 127.0.0.1:") < 12);  // the drop once; the rest is the proper client's
}

TEST_CASE("abuse: a client that sends its handshake a byte a second is dropped after the handshake timeout") {
    constexpr double timeout = 2.5;
    auto s = std::make_unique<served>(quick(timeout, 10, 3));
    REQUIRE(s->start());
    tcp_client loris;
    REQUIRE(loris.connect(s->tcp.port()));
    const auto t0 = clock_type::now();
    const auto sync0 = arcos::cmd::sync0();
    std::size_t sent = 0;
    auto last_byte = clock_type::now() - std::chrono::seconds(1);
    const auto trickle = [&] {
        if (sent < sync0.wire().size() && since(last_byte) >= 1.0) {
            loris.send_bytes(sync0.wire().data() + sent, 1);
            ++sent;
            last_byte = clock_type::now();
        }
    };
    tcp_client proper;
    const auto waited = connect_when_free(proper, s->tcp.port(), timeout + 3.0, trickle);
    REQUIRE(waited);
    const double served_after = since(t0);
    MESSAGE("proper client served ", served_after, " s after the slow one connected (it had sent ", sent, " bytes)");
    CHECK(served_after < timeout + 1.0);
    CHECK(sent >= 2);
    CHECK(loris.wait_hang_up(1.0));

    s->join();
    CHECK(s->count("no session opened by 127.0.0.1:") == 1);
    CHECK(s->count("bytes received, handshake at sync0); client dropped") == 1);
    CHECK(s->lines() - s->count("refused 127.0.0.1:") < 12);
}

TEST_CASE("abuse: in a session, a client that sends no complete packet is dropped after the idle timeout") {
    constexpr double timeout = 1.5;
    auto s = std::make_unique<served>(quick(5, timeout, 3));
    REQUIRE(s->start());
    tcp_client idle;
    REQUIRE(idle.connect(s->tcp.port()));
    REQUIRE(handshake(idle));
    const auto t0 = clock_type::now();  // OPEN: the last complete packet
    REQUIRE(idle.wait_sip(1.0));        // it was read
    // Half a PULSE, then nothing: bytes, but no complete packet.
    const auto pulse = arcos::cmd::pulse();
    REQUIRE(idle.send_bytes(pulse.wire().data(), 3));
    CHECK(idle.wait_hang_up(timeout + 1.0));
    const double dropped_after = since(t0);
    MESSAGE("idle client dropped after ", dropped_after, " s");
    CHECK(dropped_after >= timeout - 0.05);
    CHECK(dropped_after < timeout + 1.0);
    tcp_client proper;
    const auto waited = connect_when_free(proper, s->tcp.port(), 2.0);
    REQUIRE(waited);
    CHECK(*waited < 1.0);

    s->join();
    INFO(s->all());
    CHECK(s->count("no complete packet from 127.0.0.1:") == 1);
    CHECK(s->count("for 1.5 s (3 bytes received meanwhile); client dropped") == 1);
    CHECK(s->logged("watchdog: no packet for 2.0 s") == false);  // the idle timeout came first here
}

TEST_CASE("abuse: a client that never reads is dropped after the output timeout, logged once") {
    constexpr double timeout = 1.0;
    sim::server_options so;
    so.cycle = 0.01;  // 100 SIPs a second fill the buffers sooner
    auto s = std::make_unique<served>(quick(5, 10, timeout), so);
    REQUIRE(s->start());
    tcp_client deaf;
    REQUIRE(deaf.connect(s->tcp.port(), 1024));  // a small receive buffer
    REQUIRE(handshake(deaf));
    const auto t0 = clock_type::now();
    // From now on it never reads, but keeps the session alive with PULSE.
    auto last_pulse = clock_type::now();
    const auto keep_alive = [&] {
        if (since(last_pulse) >= 0.1) {
            deaf.send(arcos::cmd::pulse());
            last_pulse = clock_type::now();
        }
    };
    tcp_client proper;
    const auto waited = connect_when_free(proper, s->tcp.port(), 10.0, keep_alive);
    REQUIRE(waited);
    const auto served_at = clock_type::now();
    MESSAGE("proper client served ", since(t0), " s after the deaf one stopped reading");

    s->join();
    INFO(s->all());
    REQUIRE(s->count("output queue full for 127.0.0.1:") == 1);
    const auto drop = s->find("output queue full for 127.0.0.1:");
    REQUIRE(drop);
    CHECK(drop->first.find("client dropped") != std::string::npos);
    CHECK(drop->first.find(" packets dropped, ") != std::string::npos);
    const double blocked = seconds_in(drop->first);
    CHECK(blocked >= timeout - 0.05);
    CHECK(blocked < timeout + 0.5);
    // The output stopped draining `blocked` s before the drop; the proper
    // client was served within the timeout + 1 s of that.
    const double from_block = std::chrono::duration<double>(served_at - drop->second).count() + blocked;
    MESSAGE("output blocked ", blocked, " s before the drop; proper client served ", from_block, " s after the block");
    CHECK(from_block < timeout + 1.0);
    CHECK(since(t0) < 10.0);
    CHECK(s->lines() - s->count("refused 127.0.0.1:") < 12);  // no line per turn
}

TEST_CASE("abuse: a flood of random bytes does not delay the SIPs") {
    sim::server_options so;
    so.cycle = 0.1;
    auto s = std::make_unique<served>(quick(5, 30, 3), so);
    REQUIRE(s->start());
    tcp_client c;
    REQUIRE(c.connect(s->tcp.port()));
    REQUIRE(handshake(c));
    REQUIRE(c.wait_sip(1.0));

    std::atomic<bool> done{false};
    std::atomic<std::uint64_t> flooded{0};
    const int fd = c.fd();
    std::thread flooder([&] {
        std::mt19937 rng{12345};
        std::vector<std::uint8_t> chunk(65536);
        while (!done.load()) {
            for (auto& b : chunk) b = static_cast<std::uint8_t>(rng());
            pollfd p{fd, POLLOUT, 0};
            if (::poll(&p, 1, 100) <= 0) continue;
            const ssize_t n = ::send(fd, chunk.data(), chunk.size(), MSG_NOSIGNAL | MSG_DONTWAIT);
            if (n > 0) flooded += static_cast<std::uint64_t>(n);
            if (n < 0 && errno != EAGAIN && errno != EWOULDBLOCK && errno != EINTR) break;
        }
    });
    std::vector<double> arrivals;
    const auto t0 = clock_type::now();
    while (since(t0) < 3.0) {
        if (!c.wait_sip(1.0)) break;
        arrivals.push_back(since(t0));
    }
    done = true;
    flooder.join();
    const double seconds = since(t0);

    double max_gap = arrivals.empty() ? seconds : arrivals.front();
    for (std::size_t i = 1; i < arrivals.size(); ++i) max_gap = std::max(max_gap, arrivals[i] - arrivals[i - 1]);
    MESSAGE(arrivals.size(), " SIPs in ", seconds, " s under a flood of ", flooded.load() / 1e6,
            " MB; the longest gap between SIPs ", max_gap * 1000, " ms");
    CHECK(flooded.load() > 1'000'000);      // it was a flood
    CHECK(arrivals.size() >= 25);           // about 30 at 100 ms
    CHECK(max_gap <= 2.5 * so.cycle);       // the limit set for the server
    s->join();
    MESSAGE("the server read ", s->tcp.session().bytes_in() / 1e6, " MB");
    CHECK(s->tcp.session().bytes_in() > 1'000'000);  // it read the flood (and threw it away)
}

TEST_CASE("abuse: after a freeze (the clock jumps 3 s) the server carries on without a burst of SIPs") {
    std::atomic<std::int64_t> offset_ns{0};
    auto s = std::make_unique<served>(quick(5, 2.0, 3));  // an idle timeout shorter than the freeze
    s->tcp.set_clock([&] { return clock_type::now() + std::chrono::nanoseconds(offset_ns.load()); });
    REQUIRE(s->start());
    tcp_client c;
    REQUIRE(c.connect(s->tcp.port()));
    REQUIRE(handshake(c));
    REQUIRE(c.send(arcos::cmd::enable(true)));
    REQUIRE(c.send(arcos::cmd::vel(200)));
    arcos::robot_state state;
    const auto drive = [&](double for_s) {
        int sips = 0;
        const auto t0 = clock_type::now();
        while (since(t0) < for_s) {
            const auto p = c.wait_sip(1.0);
            if (!p) break;
            ++sips;
            (void)arcos::decode_sip(p->view(), arcos::p3dx_sh, state);
            c.send(arcos::cmd::vel(200));
        }
        return sips;
    };
    CHECK(drive(1.0) >= 5);
    const double x_before = state.xpos;

    offset_ns += 3'000'000'000;  // the process "was stopped" for 3 s
    const int after = drive(0.6);
    MESSAGE(after, " SIPs in the 0.6 s after the jump; x ", x_before, " -> ", state.xpos, " mm");
    CHECK(after >= 2);
    CHECK(after <= 9);                       // about 6; catching up would send 30 more
    CHECK(state.xpos - x_before < 400);      // 3 s at 200 mm/s would add 600 mm
    CHECK(state.xpos - x_before > 20);       // still driving
    CHECK_FALSE(c.eof());

    s->join();
    INFO(s->all());
    CHECK(s->count("simulation time skipped") == 1);
    CHECK(s->count("resumed after 3.") == 1);
    CHECK(s->count("client dropped") == 0);  // the timeouts skip the freeze too
    CHECK(s->tcp.session().freezes() == 1);
}

TEST_CASE("abuse: line noise in and out") {
    SUBCASE("every byte received replaced: no handshake, dropped by the handshake timeout") {
        auto o = quick(1.0, 10, 3);
        o.session.noise_in = 1.0;
        auto s = std::make_unique<served>(o);
        REQUIRE(s->start());
        tcp_client c;
        REQUIRE(c.connect(s->tcp.port()));
        CHECK_FALSE(handshake(c));
        CHECK(c.wait_hang_up(2.0));
        s->join();
        CHECK(s->count("handshake done") == 0);
        CHECK(s->count("no session opened by") == 1);
        CHECK(s->tcp.session().noise_in_corrupted() > 0);
    }
    SUBCASE("a few bytes sent replaced: most SIPs arrive, some are lost to bad checksums") {
        auto o = quick(5, 10, 3);
        o.session.noise_out = 0.005;
        o.session.noise_seed = 3;
        sim::server_options so;
        so.cycle = 0.02;
        auto s = std::make_unique<served>(o, so);
        REQUIRE(s->start());
        tcp_client c;
        REQUIRE(c.connect(s->tcp.port()));
        int good = 0;
        bool shaken = false;
        for (int attempt = 0; attempt != 5 && !shaken; ++attempt) shaken = handshake(c);
        REQUIRE(shaken);
        const auto t0 = clock_type::now();
        while (since(t0) < 1.5) {
            if (!c.wait_sip(0.5)) break;
            ++good;
            c.send(arcos::cmd::pulse());
        }
        s->join();
        const auto corrupted = s->tcp.session().noise_out_corrupted();
        MESSAGE(good, " good SIPs in 1.5 s at 20 ms; ", corrupted, " bytes corrupted");
        CHECK(corrupted > 0);
        CHECK(good >= 30);   // about 75 sent
        CHECK(good < 75);    // some lost
    }
}
