// The connection against malicious or broken servers, in process and on
// simulated time: a fake robot that answers the handshake and sends SIPs
// as told, or misbehaves as a case asks (malformed CONFIG and SYNC2
// replies, control characters in the robot's name, noise, wrong lengths,
// floods, split packets, reboots). Every case checks that the connection
// neither crashes nor hangs, that its status and message say what happened,
// and that no update() handled more than its read budget (64 reads of 512
// bytes); in an optimised build without sanitizers every update() must
// also take under 50 ms.
#include <algorithm>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <doctest/doctest.h>

#include "borg/body/arcos/config_packet.hpp"
#include "borg/body/arcos/identity.hpp"
#include "borg/body/arcos/sip_encoder.hpp"
#include "borg/body/in_process_link.hpp"
#include "borg/body/pioneer_connection.hpp"

namespace {

namespace arcos = borg::body::arcos;
namespace body = borg::body;

#if defined(__SANITIZE_ADDRESS__)
#define HOSTILE_SANITIZED 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(undefined_behavior_sanitizer)
#define HOSTILE_SANITIZED 1
#endif
#endif
#if defined(NDEBUG) && !defined(HOSTILE_SANITIZED)
constexpr bool check_update_time = true;
#else
constexpr bool check_update_time = false;
#endif

constexpr std::size_t read_budget = 64 * 512;  // what one update() may read

std::vector<std::uint8_t> bytes_of(const arcos::packet& p) { return {p.wire().begin(), p.wire().end()}; }
std::vector<std::uint8_t> bytes_of(const std::optional<arcos::packet>& p) {
    REQUIRE(p.has_value());
    return bytes_of(*p);
}

/// No byte under 0x20 and no DEL: nothing a terminal would act on.
bool printable(std::string_view s) {
    return std::none_of(s.begin(), s.end(), [](char c) {
        const auto b = static_cast<unsigned char>(c);
        return b < 0x20 || b == 0x7F;
    });
}

/// A robot on the other end of an in-process link. By default an honest
/// p3dx-sh: it echoes SYNC0 and SYNC1, names itself after SYNC2, opens on
/// OPEN, answers CONFIG and sends a SIP every 100 ms of its clock (step()).
/// A case can take any command first (on_command), add output every step
/// (on_step), hand its bytes out in small pieces (read_chunk, step_budget),
/// reboot and power on again.
struct fake_robot {
    enum class mode : std::uint8_t { off, sync0, sync1, sync2, ready, open };

    std::string name = "robbie";
    std::string robot_class = "Pioneer";
    std::string subclass = "p3dx-sh";
    std::optional<arcos::packet> config_reply = arcos::encode_config({});
    bool sips = true;
    double sip_cycle = 0.1;
    std::size_t read_chunk = std::numeric_limits<std::size_t>::max();   // bytes per read() at most
    std::size_t step_budget = std::numeric_limits<std::size_t>::max();  // bytes per step() at most
    std::function<bool(fake_robot&, std::uint8_t)> on_command;          // true: handled, not answered here
    std::function<void(fake_robot&)> on_step;

    mode state = mode::sync0;
    arcos::decoder in{arcos::type_set::all()};
    std::deque<std::uint8_t> out;
    std::vector<std::uint8_t> commands;  // every command number received
    double clock = 0;
    double next_sip = 0;
    std::uint64_t bytes_out = 0;  // handed to the client
    std::size_t budget_left = std::numeric_limits<std::size_t>::max();
    arcos::robot_report report{};

    void push(const std::vector<std::uint8_t>& b) { out.insert(out.end(), b.begin(), b.end()); }
    void push(const arcos::packet& p) { out.insert(out.end(), p.wire().begin(), p.wire().end()); }
    void push_sip() { push(arcos::encode_sip(report, arcos::p3dx_sh).pkt); }
    std::vector<std::uint8_t> identity() const {
        return bytes_of(arcos::packet_writer{2}.cstring(name).cstring(robot_class).cstring(subclass).finish());
    }
    /// Power lost: silent, deaf, its output gone, until power_on().
    void reboot() {
        state = mode::off;
        out.clear();
    }
    void power_on() {
        state = mode::sync0;
        in.reset();
    }

    void handle(std::uint8_t c) {
        switch (state) {
            case mode::off: return;
            case mode::sync0:
                if (c == 0) {
                    push(arcos::sync_echo(0));
                    state = mode::sync1;
                }
                return;
            case mode::sync1:
                if (c == 1) {
                    push(arcos::sync_echo(1));
                    state = mode::sync2;
                } else if (c == 0) {
                    push(arcos::sync_echo(0));
                }
                return;
            case mode::sync2:
                if (c == 2) {
                    push(identity());
                    state = mode::ready;
                } else if (c == 0) {
                    push(arcos::sync_echo(0));
                    state = mode::sync1;
                }
                return;
            case mode::ready:
                if (c == 1) {
                    state = mode::open;
                    next_sip = clock + sip_cycle;
                }
                return;
            case mode::open:
                if (c == 2) {
                    state = mode::sync0;
                } else if (c == static_cast<std::uint8_t>(arcos::command::config) && config_reply) {
                    push(*config_reply);
                }
                return;
        }
    }

    std::size_t write(const std::uint8_t* data, std::size_t n) {
        in.feed(arcos::byte_span{data, n}, clock, [this](arcos::packet_view p) {
            commands.push_back(p.type());
            if (on_command && on_command(*this, p.type())) return;
            handle(p.type());
        });
        return n;
    }
    std::size_t read(std::uint8_t* buf, std::size_t n) {
        std::size_t k = std::min({n, read_chunk, budget_left, out.size()});
        for (std::size_t i = 0; i != k; ++i) {
            buf[i] = out.front();
            out.pop_front();
        }
        budget_left -= k;
        bytes_out += k;
        return k;
    }
    void step(double dt) {
        clock += dt;
        budget_left = step_budget;
        if (state == mode::open && sips && clock >= next_sip) {
            push_sip();
            next_sip += sip_cycle;
        }
        if (on_step) on_step(*this);
    }
};

using fake_link = body::in_process_link<fake_robot>;
using connection = body::pioneer_connection<fake_link, body::manual_clock>;

/// The fake robot, a connection to it on simulated time, and the largest
/// update() seen (bytes read and, on the steady clock, time taken).
struct rig {
    double t = 0;
    fake_robot robot;
    connection conn;
    std::uint64_t max_update_bytes = 0;
    double max_update_time = 0;
    std::uint64_t updates = 0;

    explicit rig(const body::connection_options& o = {}, std::string_view describe = "fake robot")
        : conn{fake_link{robot, describe}, body::manual_clock{&t}, o} {}

    void update() {
        const auto bytes_before = robot.bytes_out;
        const auto start = std::chrono::steady_clock::now();
        conn.update();
        const double took = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        max_update_time = std::max(max_update_time, took);
        max_update_bytes = std::max(max_update_bytes, robot.bytes_out - bytes_before);
        ++updates;
    }
    void tick(double dt = 0.01) {
        robot.step(dt);
        t += dt;
        update();
    }
    void run(double seconds, double dt = 0.01) {
        const auto n = static_cast<long>(seconds / dt + 0.5);
        for (long i = 0; i != n; ++i) tick(dt);
    }
    /// The handshake, one update every 10 ms, bounded by 60 s of simulated time.
    bool connect() {
        conn.start();
        for (int i = 0; i != 6000 && conn.status() == body::link_status::connecting; ++i) tick();
        return conn.status() == body::link_status::connected;
    }
    /// Runs until `status` (or `seconds` passed); true if it came.
    bool run_until(body::link_status status, double seconds, double dt = 0.01) {
        const auto n = static_cast<long>(seconds / dt + 0.5);
        for (long i = 0; i != n && conn.status() != status; ++i) tick(dt);
        return conn.status() == status;
    }
    std::string message() const { return std::string{conn.message()}; }
    std::string error() const { return std::string{conn.error()}; }

    /// No update() read more than its budget, and (optimised, no sanitizers) none took 50 ms.
    void check_bounded() const {
        CHECK(updates > 0);
        CHECK(max_update_bytes <= read_budget);
        if (check_update_time) CHECK(max_update_time < 0.05);
    }
};

/// Deterministic junk (a linear congruential generator).
struct junk {
    std::uint32_t s = 12345;
    std::uint8_t next() {
        s = s * 1103515245u + 12345u;
        return static_cast<std::uint8_t>(s >> 16);
    }
    std::vector<std::uint8_t> bytes(std::size_t n) {
        std::vector<std::uint8_t> v(n);
        for (auto& b : v) b = next();
        return v;
    }
};

/// A SIP's data bytes (what follows the type byte).
std::vector<std::uint8_t> sip_data(const arcos::robot_report& r = {}) {
    const auto p = arcos::encode_sip(r, arcos::p3dx_sh).pkt;
    return {p.data().begin(), p.data().end()};
}
std::vector<std::uint8_t> packet_of(std::uint8_t type, const std::vector<std::uint8_t>& data,
                                    std::size_t limit = arcos::max_count) {
    return bytes_of(arcos::packet_writer{type, limit}.bytes(arcos::byte_span{data.data(), data.size()}).finish());
}

}  // namespace

// ------------------------------------------------------------ the four findings

TEST_CASE("hostile: a malformed CONFIG packet does not replace the last good one, and is said") {
    rig r;
    REQUIRE(r.connect());
    r.run(0.3);
    REQUIRE(r.conn.config().has_value());
    CHECK(r.conn.config()->sip_cycle == 100);

    // A CONFIG that ends after its class and subclass strings.
    r.robot.push(bytes_of(arcos::packet_writer{arcos::config_packet_type}.cstring("Pioneer").cstring("p3dx-sh").finish()));
    r.run(0.05);
    REQUIRE(r.conn.config().has_value());  // the good one is kept
    CHECK(r.conn.config()->sip_cycle == 100);
    CHECK(r.conn.config()->subclass == "p3dx-sh");
    CHECK(r.message() ==
          "a CONFIG packet from fake robot could not be read (16 data bytes: it ends before its required fields "
          "do); the last good one is kept");
    CHECK(r.conn.status() == body::link_status::connected);
    CHECK(r.conn.stats().bad_configs == 1);

    // Said once a session; the next bad one is only counted.
    r.run(0.5);
    const std::string later = r.message();
    r.robot.push(bytes_of(arcos::packet_writer{arcos::config_packet_type}.u8(1).finish()));
    r.run(0.05);
    CHECK(r.conn.stats().bad_configs == 2);
    CHECK(r.message() == later);
    CHECK(r.conn.config()->sip_cycle == 100);

    // A good one still replaces the last good one.
    arcos::robot_config other;
    other.sip_cycle = 50;
    r.robot.push(bytes_of(arcos::encode_config(other)));
    r.run(0.05);
    CHECK(r.conn.config()->sip_cycle == 50);
    r.check_bounded();
}

TEST_CASE("hostile: only malformed CONFIG packets in the handshake: connected without one, and said") {
    rig r;
    r.robot.config_reply = arcos::packet_writer{arcos::config_packet_type}.cstring("Pioneer").finish();
    REQUIRE(r.connect());
    CHECK_FALSE(r.conn.config().has_value());
    CHECK(r.conn.stats().bad_configs >= 4);  // each CONFIG request got one
    CHECK(r.message().rfind("connected to fake robot: robbie (Pioneer p3dx-sh); no readable CONFIG (", 0) == 0);
    CHECK(r.t == doctest::Approx(1.1).epsilon(0.05));  // open_delay, then config_timeout
    r.check_bounded();
}

TEST_CASE("hostile: escape_text") {
    const auto esc = [](std::string_view in, std::size_t cap = 64) {
        char out[64];
        return std::string{out, arcos::escape_text(in, out, cap)};
    };
    CHECK(esc("p3dx-sh") == "p3dx-sh");
    CHECK(esc("") == "");
    CHECK(esc("\x1b[31mred") == "\\x1B[31mred");
    CHECK(esc(std::string_view{"a\0b", 3}) == "a\\x00b");
    CHECK(esc("tab\there\x7f") == "tab\\x09here\\x7F");
    CHECK(esc("caf\xC3\xA9 \xE2\x82\xAC \xF0\x9F\xA4\x96") == "caf\xC3\xA9 \xE2\x82\xAC \xF0\x9F\xA4\x96");  // valid
    CHECK(esc("\xC2\x9B" "2J") == "\\xC2\\x9B2J");                // C1 CSI
    CHECK(esc("\xE2\x80\xAE" "abc") == "\\xE2\\x80\\xAEabc");     // right-to-left override
    CHECK(esc("\xFF\xFE") == "\\xFF\\xFE");
    CHECK(esc("\xC0\xAF") == "\\xC0\\xAF");                       // overlong '/'
    CHECK(esc("\xED\xA0\x80") == "\\xED\\xA0\\x80");              // a surrogate
    CHECK(esc("\xF4\x90\x80\x80") == "\\xF4\\x90\\x80\\x80");     // past U+10FFFF
    CHECK(esc("ab\xC3") == "ab\\xC3");                            // a cut sequence
    CHECK(esc("\xC3(") == "\\xC3(");                              // the next byte read afresh
    // Cut between whole characters, marked.
    CHECK(esc("abcdefghij", 8) == "abcde...");
    CHECK(esc("abcdefgh", 8) == "abcdefgh");
    CHECK(esc("abcd\x1b\x1b", 8) == "abcd...");
    CHECK(esc("ab\xC3\xA9\xC3\xA9\xC3\xA9", 7) == "ab\xC3\xA9...");
    CHECK(esc("ab\xC3\xA9\xC3\xA9\xC3\xA9", 8) == "ab\xC3\xA9\xC3\xA9\xC3\xA9");
    static_assert(arcos::escape_text("ok", nullptr, 0) == 0);
}

TEST_CASE("hostile: control characters in the robot's name, class and subclass never reach a message") {
    SUBCASE("name and class: escaped as \\xNN, the robot is accepted") {
        rig r;
        r.robot.name = "\x1b[2J\x1b]0;owned\x07robbie";
        r.robot.robot_class = "Pio\x7fneer\r\n";
        REQUIRE(r.connect());
        CHECK(printable(r.conn.robot_name()));
        CHECK(printable(r.conn.robot_class()));
        CHECK(printable(r.message()));
        CHECK(r.conn.robot_name() == "\\x1B[2J\\x1B]0;owned\\x07robbie");
        CHECK(r.conn.robot_class() == "Pio\\x7Fneer\\x0D\\x0A");
        CHECK(r.conn.params() == &arcos::p3dx_sh);
        CHECK(r.message() ==
              "connected to fake robot: \\x1B[2J\\x1B]0;owned\\x07robbie (Pio\\x7Fneer\\x0D\\x0A p3dx-sh)");
        r.check_bounded();
    }
    SUBCASE("a normal subclass in capitals still picks its parameters; UTF-8 passes") {
        rig r;
        r.robot.subclass = "P3DX-SH";
        r.robot.name = "R\xC3\xB6" "bbie";
        REQUIRE(r.connect());
        CHECK(r.conn.robot_subclass() == "p3dx-sh");
        CHECK(r.conn.params() == &arcos::p3dx_sh);
        CHECK(r.conn.robot_name() == "R\xC3\xB6" "bbie");
    }
    SUBCASE("a subclass with an escape sequence: refused, and the error is printable") {
        rig r{{.request_config = false}};
        r.robot.subclass = "p3dx-sh\x1b[31m";
        CHECK_FALSE(r.connect());
        CHECK(printable(r.error()));
        CHECK(r.error() ==
              "cannot connect to fake robot: no parameters for robot subclass 'p3dx-sh\\x1B[31m' (robot 'robbie', "
              "class 'Pioneer')");
    }
}

TEST_CASE("hostile: noise in place of the SYNC0 echo is told apart from silence") {
    rig r;
    junk j;
    r.robot.on_command = [](fake_robot&, std::uint8_t) { return true; };  // never answers
    r.robot.on_step = [&j](fake_robot& f) {
        for (const auto b : j.bytes(337)) {
            if (b != 0xFA) f.out.push_back(b);  // no header: none a packet
        }
    };
    CHECK_FALSE(r.connect());
    const std::string e = r.error();
    const std::string head = "cannot connect to fake robot: no answer to SYNC0 after 5 tries (" +
                             std::to_string(r.robot.bytes_out) + " bytes arrived, none a valid packet";
    CHECK(r.robot.bytes_out > 150000);
    CHECK(e.rfind(head, 0) == 0);
    CHECK(e.find("wrong baud rate or not an ARCOS robot?)") != std::string::npos);
    CHECK(r.conn.stats().bytes_received == r.robot.bytes_out);
    r.check_bounded();
}

TEST_CASE("hostile: noise with false headers: the error counts what the decoder dropped") {
    rig r;
    junk j;
    r.robot.on_command = [](fake_robot&, std::uint8_t) { return true; };
    r.robot.on_step = [&j](fake_robot& f) {
        auto b = j.bytes(200);
        b[17] = 0xFA;  // a header with a count under 3 ...
        b[18] = 0xFB;
        b[19] = 0x01;
        b[90] = 0xFA;  // ... and one whose checksum fails
        b[91] = 0xFB;
        b[92] = 0x04;
        f.push(b);
    };
    CHECK_FALSE(r.connect());
    const auto& d = r.conn.decoder_stats();
    CHECK(d.bad_length >= 500);
    CHECK(d.bad_checksum >= 1);
    const std::string e = r.error();
    CHECK(e.rfind("cannot connect to fake robot: no answer to SYNC0 after 5 tries (" + std::to_string(r.robot.bytes_out) +
                      " bytes arrived, none a valid packet: ",
                  0) == 0);
    CHECK(e.find(std::to_string(d.bad_length) + " bad lengths") != std::string::npos);
    CHECK(e.find(" junk bytes") != std::string::npos);
    CHECK(e.find("wrong baud rate or not an ARCOS robot?)") != std::string::npos);
}

TEST_CASE("hostile: an unreadable reply to SYNC2 says what is wrong with it") {
    struct reply_case {
        const char* what;
        std::vector<std::uint8_t> reply;
        const char* error;
    };
    const std::vector<reply_case> cases{
        {"a bare echo", bytes_of(arcos::sync_echo(2)),
         "cannot connect to fake robot: the reply to SYNC2 could not be read (it has no data: the robot's name, "
         "class and subclass are missing)"},
        {"the name only", bytes_of(arcos::packet_writer{2}.cstring("robbie").finish()),
         "cannot connect to fake robot: the reply to SYNC2 could not be read (it ends after the robot's name "
         "'robbie': its class and subclass are missing)"},
        {"no subclass", bytes_of(arcos::packet_writer{2}.cstring("robbie").cstring("Pioneer").finish()),
         "cannot connect to fake robot: the reply to SYNC2 could not be read (it ends after the robot's name "
         "'robbie' and class 'Pioneer': its subclass is missing)"},
    };
    for (const auto& c : cases) {
        CAPTURE(c.what);
        rig r;
        const auto reply = c.reply;
        r.robot.on_command = [reply](fake_robot& f, std::uint8_t cmd) {
            if (cmd != 2 || f.state != fake_robot::mode::sync2) return false;
            f.push(reply);
            return true;
        };
        CHECK_FALSE(r.connect());
        CHECK(r.conn.status() == body::link_status::failed);
        CHECK(r.error() == c.error);
        CHECK(r.t < 1.0);  // said at once, not after restarts and timeouts
    }
}

// ------------------------------------------------------------ the regression suite

TEST_CASE("hostile: SIPs too short to read are counted, and their loss is reported") {
    rig r;
    REQUIRE(r.connect());
    r.run(0.5);
    const auto good = r.conn.state().sips;
    REQUIRE(good >= 4);
    r.robot.sips = false;
    const auto data = sip_data();
    r.robot.on_step = [&](fake_robot& f) {
        if (static_cast<long>(f.clock * 100 + 0.5) % 10 == 0) f.push(packet_of(0x32, {data.begin(), data.begin() + 10}));
    };
    REQUIRE(r.run_until(body::link_status::sip_lost, 3.0));
    CHECK(r.conn.state().sips == good);
    CHECK(r.conn.stats().bad_sips >= 15);
    CHECK(r.message().rfind("no SIP from fake robot for 2.0 s: STOP, VEL 0 and RVEL 0 sent (", 0) == 0);
    CHECK(r.message().find(" SIPs came too short to read)") != std::string::npos);
    r.check_bounded();
}

TEST_CASE("hostile: SIPs longer than their fields are read, the rest ignored") {
    rig r;
    REQUIRE(r.connect());
    r.robot.sips = false;
    arcos::robot_report rep;
    rep.battery = 12.3;
    auto data = sip_data(rep);
    data.resize(data.size() + 120, 0xEE);
    r.robot.on_step = [&](fake_robot& f) {
        if (static_cast<long>(f.clock * 100 + 0.5) % 10 == 0) f.push(packet_of(0x32, data));
    };
    r.run(1.0);
    CHECK(r.conn.state().sips >= 9);
    CHECK(r.conn.state().sip.battery == doctest::Approx(12.3));
    CHECK(r.conn.stats().bad_sips == 0);
    CHECK(r.conn.status() == body::link_status::connected);
    r.check_bounded();
}

TEST_CASE("hostile: packet types never announced are dropped; SIPs go on") {
    rig r;
    REQUIRE(r.connect());
    r.robot.on_step = [](fake_robot& f) {
        f.push(packet_of(0x77, {1, 2, 3}));           // a type no robot sends
        f.push(packet_of(0x90, {0xFF, 0xFF, 0xFF}));  // ENCODER, never asked for
        f.push(packet_of(0xE0, {}));                  // GRIPPER, empty
        f.push(packet_of(0x62, {0x01}));              // SIMSTAT, cut
        f.push(packet_of(0x00, {}));                  // a SYNC0 echo in the session
        f.push(packet_of(0x02, {}));                  // a bare SYNC2 echo in the session
    };
    const auto before = r.conn.state().sips;
    r.run(1.0);
    CHECK(r.conn.state().sips - before >= 9);
    CHECK(r.conn.decoder_stats().unknown_type >= 100);
    CHECK(r.conn.status() == body::link_status::connected);
    r.check_bounded();
}

TEST_CASE("hostile: sonar numbers beyond any disc and a sonar count past the end") {
    rig r;
    REQUIRE(r.connect());
    r.robot.sips = false;
    auto base = sip_data();
    // Three readings of discs 40, 200 and 255.
    std::vector<std::uint8_t> odd{base.begin(), base.begin() + 19};
    odd.back() = 3;
    for (const std::uint8_t disc : {40, 200, 255}) {
        odd.push_back(disc);
        odd.push_back(0x10);
        odd.push_back(0x00);
    }
    std::vector<std::uint8_t> past{base.begin(), base.begin() + 19};
    past.back() = 255;  // 255 readings announced, none there
    r.robot.on_step = [&](fake_robot& f) {
        const auto k = static_cast<long>(f.clock * 100 + 0.5);
        if (k % 10 == 0) f.push(packet_of(0x32, odd));
        if (k % 10 == 5) f.push(packet_of(0x32, past));
    };
    r.run(1.0);
    CHECK(r.conn.state().sips >= 9);
    CHECK(r.conn.stats().bad_sips >= 9);
    CHECK(r.conn.status() == body::link_status::connected);
    r.check_bounded();
}

TEST_CASE("hostile: a server that answers every SYNC with the SYNC0 echo fails in bounded time") {
    rig r;
    r.robot.on_command = [](fake_robot& f, std::uint8_t c) {
        if (c <= 2) f.push(arcos::sync_echo(0));
        return true;
    };
    CHECK_FALSE(r.connect());
    CHECK(r.error() == "cannot connect to fake robot: no answer to SYNC1 after 5 tries (60 bytes arrived in 10 packets; "
                       "5 repeated an earlier echo instead of answering)");
    CHECK(printable(r.error()));
    CHECK(r.t == doctest::Approx(5.0).epsilon(0.02));
    r.check_bounded();
}

TEST_CASE("hostile: a server that answers every SYNC with a wrong number stops at the restart limit") {
    rig r;
    r.robot.on_command = [](fake_robot& f, std::uint8_t c) {
        if (c == 0) f.push(arcos::sync_echo(0));
        if (c == 1) f.push(arcos::sync_echo(2));
        return true;
    };
    CHECK_FALSE(r.connect());
    CHECK(r.error() ==
          "cannot connect to fake robot: the handshake kept starting over (10 times; last reply: packet type 0x02 "
          "while waiting for the echo of SYNC1)");
    CHECK(r.conn.stats().restarts == 11);
    CHECK(r.t < 1.0);
    r.check_bounded();
}

TEST_CASE("hostile: a robot that sends SIPs whatever it is told stops at the restart limit") {
    rig r;
    r.robot.on_command = [](fake_robot&, std::uint8_t) { return true; };
    r.robot.on_step = [](fake_robot& f) {
        if (static_cast<long>(f.clock * 100 + 0.5) % 10 == 0) f.push_sip();
    };
    CHECK_FALSE(r.connect());
    CHECK(r.error() ==
          "cannot connect to fake robot: the handshake kept starting over (10 times; last reply: packet type 0x32 "
          "while waiting for the echo of SYNC0, a SIP: the robot goes on sending SIPs after CLOSE)");
    CHECK(r.conn.stats().left_open_closes == 10);
    CHECK(r.t < r.conn.options().connect_timeout);
    r.check_bounded();
}

TEST_CASE("hostile: a CONFIG flood is read within the budget; SIPs are still decoded") {
    rig r;
    REQUIRE(r.connect());
    const auto cfg = bytes_of(arcos::encode_config({}));
    r.robot.on_step = [&](fake_robot& f) {
        for (int i = 0; i != 200; ++i) f.push(cfg);  // ~25 kB every 10 ms
    };
    const auto before = r.conn.state().sips;
    const auto configs = r.conn.stats().config_packets;
    r.run(1.0);
    CHECK(r.conn.stats().config_packets - configs >= 19000);
    CHECK(r.conn.state().sips - before >= 9);
    CHECK(r.conn.status() == body::link_status::connected);
    CHECK(r.conn.config().has_value());
    r.check_bounded();
}

TEST_CASE("hostile: headers with a count of 0, 1, 2 and 255 cost only themselves") {
    SUBCASE("in the session") {
        rig r;
        REQUIRE(r.connect());
        r.run(0.2);
        for (const std::uint8_t count : {0, 1, 2, 255}) {
            CAPTURE(static_cast<int>(count));
            const auto before = r.conn.state().sips;
            const auto dropped = r.conn.decoder_stats().dropped();
            r.robot.push({0xFA, 0xFB, count});
            r.run(1.0);
            CHECK(r.conn.decoder_stats().dropped() == dropped + 1);
            CHECK(r.conn.state().sips - before >= 9);  // the SIPs a false count swallowed are found again
            CHECK(r.conn.status() == body::link_status::connected);
        }
        CHECK(r.conn.decoder_stats().bad_length == 3);
        r.check_bounded();
    }
    SUBCASE("before each echo of the handshake") {
        for (const std::uint8_t count : {0, 1, 2}) {
            CAPTURE(static_cast<int>(count));
            rig r;
            r.robot.on_command = [count](fake_robot& f, std::uint8_t c) {
                if (c <= 2 && f.state != fake_robot::mode::open) f.push({0xFA, 0xFB, count});
                return false;
            };
            CHECK(r.connect());
            CHECK(r.conn.decoder_stats().bad_length >= 3);
        }
    }
}

TEST_CASE("hostile: a burst of 1 MB of SIPs is read a budget at a time, every SIP decoded") {
    rig r;
    REQUIRE(r.connect());
    r.run(0.2);
    r.robot.sips = false;
    const auto sip = bytes_of(arcos::encode_sip({}, arcos::p3dx_sh).pkt);
    const std::size_t n = 1'000'000 / sip.size();
    for (std::size_t i = 0; i != n; ++i) r.robot.push(sip);
    const auto before = r.conn.state().sips;
    for (int i = 0; i != 200 && !r.robot.out.empty(); ++i) r.tick(0.001);
    CHECK(r.robot.out.empty());
    CHECK(r.conn.state().sips - before == n);
    CHECK(r.max_update_bytes == read_budget);
    r.check_bounded();
}

TEST_CASE("hostile: packets split byte by byte") {
    SUBCASE("one byte per read") {
        rig r;
        r.robot.read_chunk = 1;
        REQUIRE(r.connect());
        const auto before = r.conn.state().sips;
        r.run(1.0);
        CHECK(r.conn.state().sips - before >= 9);
        r.check_bounded();
    }
    SUBCASE("one byte per update, 1 ms apart (gaps well within the decoder's 0.1 s)") {
        rig r;
        r.robot.step_budget = 1;
        r.robot.sip_cycle = 0.2;  // a SIP takes 89 ms to arrive
        r.conn.start();
        for (int i = 0; i != 20000 && r.conn.status() == body::link_status::connecting; ++i) r.tick(0.001);
        REQUIRE(r.conn.status() == body::link_status::connected);
        const auto before = r.conn.state().sips;
        r.run(2.0, 0.001);
        CHECK(r.conn.state().sips - before >= 8);
        CHECK(r.conn.decoder_stats().truncated == 0);
        r.check_bounded();
    }
}

TEST_CASE("hostile: half a packet, then nothing") {
    SUBCASE("in the handshake: the echo is cut short every time") {
        rig r;
        r.robot.on_command = [](fake_robot& f, std::uint8_t c) {
            if (c == 0) f.push({0xFA, 0xFB, 0x03});
            return true;
        };
        CHECK_FALSE(r.connect());
        CHECK(r.error() == "cannot connect to fake robot: no answer to SYNC0 after 5 tries (15 bytes arrived, none a "
                           "valid packet: 5 packets cut short; wrong baud rate or not an ARCOS robot?)");
        CHECK(r.conn.decoder_stats().truncated == 5);
        r.check_bounded();
    }
    SUBCASE("in the session: half a SIP, then silence") {
        rig r;
        REQUIRE(r.connect());
        r.run(0.3);
        r.robot.sips = false;
        const auto sip = bytes_of(arcos::encode_sip({}, arcos::p3dx_sh).pkt);
        r.robot.push({sip.begin(), sip.begin() + static_cast<long>(sip.size() / 2)});
        REQUIRE(r.run_until(body::link_status::sip_lost, 3.0));
        CHECK(r.conn.decoder_stats().truncated == 1);
        CHECK(r.message().rfind("no SIP from fake robot for 2.0 s", 0) == 0);
        r.check_bounded();
    }
}

TEST_CASE("hostile: a robot that reboots mid-run") {
    SUBCASE("reconnect on: the client gets back") {
        rig r{{.reconnect = {.enabled = true, .lost_timeout = 3.0}}};
        REQUIRE(r.connect());
        r.run(0.5);
        r.robot.reboot();
        REQUIRE(r.run_until(body::link_status::sip_lost, 3.0));
        CHECK_FALSE(r.conn.state().connected);
        r.run(1.0);
        r.robot.power_on();  // answers a fresh handshake from now on
        REQUIRE(r.run_until(body::link_status::connected, 10.0));
        CHECK(r.conn.stats().reconnects == 1);
        CHECK(r.message().rfind("connected to fake robot again after ", 0) == 0);
        const auto before = r.conn.state().sips;
        r.run(1.0);
        CHECK(r.conn.state().sips - before >= 9);
        CHECK(r.conn.state().connected);
        r.check_bounded();
    }
    SUBCASE("reconnect off: sip_lost, the motors told to stop once, and it stays so") {
        rig r;
        REQUIRE(r.connect());
        r.run(0.5);
        r.robot.reboot();
        REQUIRE(r.run_until(body::link_status::sip_lost, 3.0));
        r.robot.power_on();
        r.run(10.0);
        CHECK(r.conn.status() == body::link_status::sip_lost);  // SIPs do not come back without a handshake
        CHECK_FALSE(r.conn.state().connected);
        CHECK_FALSE(r.conn.lost());
        CHECK(r.conn.stats().motor_stops == 1);
        CHECK(r.message().rfind("no SIP from fake robot for 2.0 s: STOP, VEL 0 and RVEL 0 sent", 0) == 0);
        r.check_bounded();
    }
}

TEST_CASE("hostile: SIP bytes before the SYNC0 echo") {
    SUBCASE("a whole SIP: the robot was left open; closed, and connected again") {
        rig r;
        bool first = true;
        r.robot.on_command = [&first](fake_robot& f, std::uint8_t c) {
            if (c == 0 && first) {
                first = false;
                f.push_sip();
            }
            return false;
        };
        REQUIRE(r.connect());
        CHECK(r.conn.stats().left_open_closes == 1);
        r.check_bounded();
    }
    SUBCASE("the tail of a SIP: junk, skipped") {
        rig r;
        const auto sip = bytes_of(arcos::encode_sip({}, arcos::p3dx_sh).pkt);
        r.robot.on_command = [&sip](fake_robot& f, std::uint8_t c) {
            if (c == 0 && f.state == fake_robot::mode::sync0) f.push({sip.begin() + 30, sip.end()});
            return false;
        };
        REQUIRE(r.connect());
        CHECK(r.conn.stats().left_open_closes == 0);
        CHECK(r.conn.decoder_stats().skipped_bytes > 0);
        r.check_bounded();
    }
}

TEST_CASE("hostile: a robot name of 150 bytes is cut to fit") {
    rig r;
    r.robot.name = std::string(150, 'n');
    REQUIRE(r.connect());
    CHECK(!r.conn.robot_name().empty());
    CHECK(r.conn.robot_name().size() <= 63);
    CHECK(printable(r.message()));
    r.check_bounded();
}

TEST_CASE("hostile: a link that takes no writes: the handshake fails, the queue does not overflow") {
    rig r;
    r.conn.transport().set_writable(false);
    CHECK_FALSE(r.connect());
    CHECK(r.error() == "cannot connect to fake robot: no answer to SYNC0 after 5 tries");
    CHECK(r.robot.commands.empty());
    CHECK(r.conn.pending_output() <= connection::output_capacity);
    r.check_bounded();
}
