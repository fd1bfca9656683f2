// next_due() side by side: a loop that updates only when a byte came, the
// link changed, or now() >= next_due() (as the firmware does, sleeping
// between interrupts) gives the same results as one that updates at every
// step. Each case runs two sessions against two simulated Pioneers in
// lockstep on the same simulated time steps (1 ms): loop A updates at every
// step, loop B only when due. Compared, per run: the link statuses and
// messages with their times, every packet the robot received (the client's
// bytes with their times, and the commands as the robot's ARCOS read them
// with its own time), the SIPs decoded, the decoder's counts, and the
// memory (robot keys, values and stamps) at each SIP and at each of B's
// updates. They must be identical, times included: B checks next_due() at
// the same step at which A's update would act, so it is never a step late
// (a deadline one step late fails these cases). The one difference by
// design is the stamp of robot.connected, which update(memory) writes on
// every call: B's is at most one robot cycle (0.1 s) and one step older
// than A's, and a condition isnow(robot.connected == true) (freshness
// 0.5 s) reads the same in both at every step, also in the 2 s after the
// SIPs stop and before sip_lost, while the status is still connected. B
// must also update far less often than A: in the steady SIP stream at most
// three times a SIP (it does twice: the SIP, then its commands) and fewer
// than a fifth of A's updates.
//
// Each case runs at both levels: body_controller (update(memory),
// body.next_due(), commands from set_velocity at every SIP) and the bare
// pioneer_connection (update(), connection.next_due()).
#include <algorithm>
#include <bit>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <deque>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include <doctest/doctest.h>

#include "behaviors.hpp"
#include "borg/body/arcos/sip_encoder.hpp"
#include "borg/body/body_controller.hpp"
#include "borg/body/in_process_link.hpp"
#include "borg/body/pioneer_connection.hpp"
#include "borg/memory.hpp"
#include "client_test_util.hpp"

using namespace client_test;

namespace {

constexpr double dt = 0.001;  // one step of simulated time

std::uint64_t bits(double d) { return std::bit_cast<std::uint64_t>(d); }
double from_bits(std::uint64_t b) { return std::bit_cast<double>(b); }

std::string hex(const std::vector<std::uint8_t>& b) {
    std::string s;
    char one[4];
    for (const auto x : b) {
        std::snprintf(one, sizeof one, "%02X ", static_cast<unsigned>(x));
        s += one;
    }
    return s;
}

// ------------------------------------------------------------ the client's end of the link

/// The client's end of the in-process link, watched: every packet the
/// client wrote is recorded with the client's time; writes can be limited
/// (bytes per call, bytes per step: a transport that does not take
/// everything at once); the robot's bytes can be dropped on the way
/// (`mute`, a receive line broken), and bytes can be slipped in before the
/// robot's (`inject`). readable() is what an interrupt would say: bytes
/// are there to read.
class probe_endpoint {
public:
    probe_endpoint(sim::link_endpoint<8192>& end, const double& clock) noexcept : end_(&end), clock_(&clock) {}

    std::size_t write(const std::uint8_t* data, std::size_t n) {
        n = std::min({n, per_call, budget_});
        const std::size_t k = end_->write(data, n);
        budget_ -= k;
        written_.feed(arcos::byte_span{data, k}, *clock_, [this](arcos::packet_view p) {
            sent.push_back({bits(*clock_), {p.wire().begin(), p.wire().end()}});
        });
        return k;
    }
    std::size_t read(std::uint8_t* out, std::size_t n) {
        std::size_t k = 0;
        while (k < n && !injected.empty()) {
            out[k++] = injected.front();
            injected.pop_front();
        }
        return k + end_->read(out + k, n - k);
    }
    [[nodiscard]] bool readable() const { return !injected.empty() || (end_->is_open() && end_->available() != 0); }

    /// A new step: the write budget again; a muted line loses what arrived.
    void begin_step() {
        budget_ = per_step;
        if (!mute) return;
        std::uint8_t sink[512];
        while (end_->read(sink, sizeof sink) != 0) {
        }
    }

    struct packet_record {
        std::uint64_t at;  // bits of the client's time
        std::vector<std::uint8_t> bytes;
        friend bool operator==(const packet_record&, const packet_record&) = default;
    };

    std::size_t per_call = std::numeric_limits<std::size_t>::max();
    std::size_t per_step = std::numeric_limits<std::size_t>::max();
    bool mute = false;
    std::deque<std::uint8_t> injected;
    std::vector<packet_record> sent;  // what the client wrote, packet by packet

private:
    sim::link_endpoint<8192>* end_;
    const double* clock_;
    std::size_t budget_ = std::numeric_limits<std::size_t>::max();
    arcos::decoder written_{arcos::type_set::all()};
};

using plain_link = body::in_process_link<probe_endpoint>;

/// A transport over the in-process link that can be opened again
/// (reopenable_transport), as tcp_client and serial_port can:
/// in_process_link has no reopen(), and a closed one stays closed. The
/// simulated link is closed by unplug() (the client's end closes, the
/// robot's session ends); reopen() refuses `refuse` times ("connection
/// refused"), then dials for `dial_polls` calls (in_progress), then opens
/// the link again (borg::sim::in_process::reconnect()).
class reopenable_link {
public:
    reopenable_link(probe_endpoint& p, sim::in_process& link) noexcept : probe_(&p), link_(&link) {}

    std::size_t read(std::uint8_t* out, std::size_t n) { return is_open() ? probe_->read(out, n) : 0; }
    std::size_t write(const std::uint8_t* data, std::size_t n) { return is_open() ? probe_->write(data, n) : 0; }
    void close() noexcept {
        open_ = false;
        if (link_->connected()) link_->disconnect();
    }
    [[nodiscard]] std::string_view describe() const noexcept { return "reopenable link"; }
    [[nodiscard]] bool is_open() const noexcept { return open_ && link_->connected(); }
    [[nodiscard]] std::string_view last_error() const noexcept {
        return is_open() ? std::string_view{} : (refused_ ? "connection refused" : "the link was closed");
    }
    body::reopen_result reopen() noexcept {
        if (!dialing_) {
            close();
            if (refuse > 0) {
                --refuse;
                refused_ = true;
                return body::reopen_result::failed;
            }
            dialing_ = true;
            polls_left_ = dial_polls;
        }
        if (polls_left_ > 0) {
            --polls_left_;
            return body::reopen_result::in_progress;
        }
        dialing_ = false;
        refused_ = false;
        link_->reconnect();
        open_ = true;
        ++opened;
        return body::reopen_result::open;
    }

    int refuse = 0;
    int dial_polls = 0;
    int opened = 0;

private:
    probe_endpoint* probe_;
    sim::in_process* link_;
    bool open_ = true;
    bool dialing_ = false;
    bool refused_ = false;
    int polls_left_ = 0;
};

static_assert(body::reopenable_transport<reopenable_link>);
static_assert(!body::reopenable_transport<plain_link>);

// ------------------------------------------------------------ what a run is compared on

struct status_record {
    std::uint64_t at;
    body::link_status status;
    friend bool operator==(const status_record&, const status_record&) = default;
};
struct message_record {
    std::uint64_t at;
    std::string text;
    friend bool operator==(const message_record&, const message_record&) = default;
};
struct command_record {  // as the robot's ARCOS read it, on the robot's clock
    std::uint64_t at;
    std::uint8_t number;
    bool has_int;
    std::int16_t value;
    sim::server_state state;
    friend bool operator==(const command_record&, const command_record&) = default;
};
struct sip_record {
    std::uint64_t at;
    std::size_t decoded;  // SIPs in this update
    std::uint64_t total;
    std::uint64_t x, y, th, vel, battery;
    friend bool operator==(const sip_record&, const sip_record&) = default;
};
struct decoder_record {
    std::uint64_t at;
    arcos::decoder_stats stats;
    friend bool operator==(const decoder_record&, const decoder_record&) = default;
};
struct key_reading {
    std::string_view name;
    std::size_t index;
    bool written;
    std::uint64_t value;
    std::uint64_t at;
    friend bool operator==(const key_reading&, const key_reading&) = default;
};
using memory_snapshot = std::vector<key_reading>;
struct memory_record {
    std::uint64_t at;
    memory_snapshot keys;
    friend bool operator==(const memory_record&, const memory_record&) = default;
};

std::string describe(const status_record& r) {
    return "t=" + std::to_string(from_bits(r.at)) + " " + std::string{body::to_string(r.status)};
}
std::string describe(const message_record& r) { return "t=" + std::to_string(from_bits(r.at)) + " '" + r.text + "'"; }
std::string describe(const probe_endpoint::packet_record& r) {
    return "t=" + std::to_string(from_bits(r.at)) + " " + hex(r.bytes);
}
std::string describe(const command_record& r) {
    return "robot t=" + std::to_string(from_bits(r.at)) + " command " + std::to_string(r.number) +
           (r.has_int ? " " + std::to_string(r.value) : std::string{}) + " in " + std::string{sim::to_string(r.state)};
}
std::string describe(const sip_record& r) {
    return "t=" + std::to_string(from_bits(r.at)) + " " + std::to_string(r.decoded) + " SIPs (" +
           std::to_string(r.total) + " in all), x=" + std::to_string(from_bits(r.x)) +
           " th=" + std::to_string(from_bits(r.th)) + " vel=" + std::to_string(from_bits(r.vel));
}
std::string describe(const decoder_record& r) {
    const auto& s = r.stats;
    return "t=" + std::to_string(from_bits(r.at)) + " packets " + std::to_string(s.packets) + ", truncated " +
           std::to_string(s.truncated) + ", skipped " + std::to_string(s.skipped_bytes) + ", bad checksums " +
           std::to_string(s.bad_checksum) + ", bad lengths " + std::to_string(s.bad_length);
}
std::string describe(const key_reading& k) {
    return std::string{k.name} + "[" + std::to_string(k.index) + "]" +
           (k.written ? " = " + std::to_string(from_bits(k.value)) + " at " + std::to_string(from_bits(k.at))
                      : std::string{" never written"});
}
std::string describe(const memory_record& r) {
    return "t=" + std::to_string(from_bits(r.at)) + " (" + std::to_string(r.keys.size()) + " readings)";
}

/// "" if a and b are the same, else where they first differ.
template <class T>
std::string first_difference(const std::vector<T>& a, const std::vector<T>& b) {
    const std::size_t n = std::min(a.size(), b.size());
    for (std::size_t i = 0; i != n; ++i) {
        if (a[i] == b[i]) continue;
        std::string s = "#" + std::to_string(i) + ": A " + describe(a[i]) + " / B " + describe(b[i]);
        if constexpr (std::is_same_v<T, memory_record>) {
            for (std::size_t k = 0; k != std::min(a[i].keys.size(), b[i].keys.size()); ++k) {
                if (a[i].keys[k] == b[i].keys[k]) continue;
                s += "; first key: A " + describe(a[i].keys[k]) + " / B " + describe(b[i].keys[k]);
                break;
            }
        }
        return s;
    }
    if (a.size() == b.size()) return {};
    const bool a_longer = a.size() > b.size();
    return std::string{a_longer ? "A" : "B"} + " has more (" + std::to_string(a.size()) + " / " +
           std::to_string(b.size()) + "), the first: " + describe(a_longer ? a[n] : b[n]);
}

using memory_type = borg::memory<bc::memory_schema>;

/// Every Pioneer key of the memory: value (bits) and stamp, each array element on its own.
memory_snapshot snapshot(const memory_type& m) {
    memory_snapshot out;
    const auto read = [&]<class K>() {
        if (!body::is_robot_key(K::name, "")) return;
        if constexpr (borg::expr::array_key<K>) {
            for (std::size_t i = 0; i != K::extent; ++i) {
                const auto v = m.value(K{}, i);
                out.push_back({K::name, i, v.has_value(), v ? bits(static_cast<double>(*v)) : 0, bits(m.written_at(K{}, i))});
            }
        } else {
            const auto v = m.template value<K>();
            out.push_back({K::name, 0, v.has_value(), v ? bits(static_cast<double>(*v)) : 0,
                           bits(m.template written_at<K>())});
        }
    };
    [&]<class... K>(borg::type_list<K...>) { (read.template operator()<K>(), ...); }(memory_type::keys{});
    return out;
}

// ------------------------------------------------------------ one run

/// Which next_due() the run is on: body_controller's (update(memory),
/// commands from set_velocity at every SIP) or the bare connection's.
enum class level : std::uint8_t { body, connection };

/// One simulated Pioneer and a client session with it, updated at every
/// step (loop A) or only when due (loop B).
template <class Transport, level L>
struct run {
    using connection_type = body::pioneer_connection<Transport, body::manual_clock>;
    using body_type = body::body_controller<Transport, 1, body::manual_clock>;

    double t = 100.0;  // the client's clock; any origin works
    sim::world world{};
    sim::robot bot;
    sim::arcos_server server;
    sim::in_process link;
    probe_endpoint probe;
    connection_type conn;
    body_type body;
    memory_type memory;
    command_log log;
    const bool every_step;

    bool silent = false;  // the robot never gets a byte (and so never answers)
    bool drive = false;   // set_velocity at every SIP (body level)
    std::uint64_t updates = 0;
    bool was_open = true;

    std::vector<status_record> statuses;
    std::vector<message_record> messages;
    std::vector<sip_record> sips;
    std::vector<decoder_record> decoding;
    std::vector<memory_record> at_sips;

    run(bool every, const body::connection_options& o, const sim::server_options& so)
        : bot(world),
          server(bot, so),
          link(server),
          probe(link.client(), t),
          conn(make_transport(), body::manual_clock{&t}, o),
          body(conn),
          every_step(every) {
        log.server = &server;
        server.set_observer(&command_log::observe, &log);
        was_open = conn.transport().is_open();
        note();
    }
    run(const run&) = delete;
    run& operator=(const run&) = delete;

    Transport make_transport() {
        if constexpr (std::is_same_v<Transport, reopenable_link>) {
            return reopenable_link{probe, link};
        } else {
            return plain_link{probe, "in-process simulator"};
        }
    }

    [[nodiscard]] double next_due() const {
        if constexpr (L == level::body) {
            return body.next_due();
        } else {
            return conn.next_due();
        }
    }

    /// Loop B's rule: a byte came, the link opened or closed, or next_due() passed.
    [[nodiscard]] bool due() const { return probe.readable() || conn.transport().is_open() != was_open || t >= next_due(); }

    /// One step of simulated time, then an update if this loop does one now. True if it did.
    bool step() {
        if (!silent) link.step(dt);
        t += dt;
        probe.begin_step();
        if (!every_step && !due()) return false;
        update();
        return true;
    }

    void update() {
        ++updates;
        std::size_t n = 0;
        if constexpr (L == level::body) {
            n = body.update(memory);
        } else {
            n = conn.update();
        }
        was_open = conn.transport().is_open();
        note();
        if (n != 0) {
            const auto& s = conn.state();
            sips.push_back({bits(t), n, s.sips, bits(s.pose.x), bits(s.pose.y), bits(s.pose.th), bits(s.sip.vel),
                            bits(s.sip.battery)});
            if constexpr (L == level::body) {
                at_sips.push_back({bits(t), snapshot(memory)});
                if (drive) {
                    const double k = static_cast<double>(s.sips % 23);  // a changing request: new VEL, RVEL
                    body.pioneer(0).set_velocity(0.1 + 0.01 * k, 0.2 - 0.02 * k);
                }
            }
        }
    }

    /// Records what changed (after an update, or after a call made outside one).
    void note() {
        if (statuses.empty() || statuses.back().status != conn.status()) statuses.push_back({bits(t), conn.status()});
        if (messages.empty() || messages.back().text != conn.message()) messages.push_back({bits(t), std::string{conn.message()}});
        if (decoding.empty() || !(decoding.back().stats == conn.decoder_stats()))
            decoding.push_back({bits(t), conn.decoder_stats()});
    }

    [[nodiscard]] std::vector<command_record> commands() const {
        std::vector<command_record> out;
        for (const auto& r : log.all) out.push_back({bits(r.at), r.number, r.has_int, r.value, r.state});
        return out;
    }
    /// When the first status s came after `from` (NaN if none).
    [[nodiscard]] double when(body::link_status s, double from = 0) const {
        for (const auto& r : statuses) {
            if (r.status == s && from_bits(r.at) >= from) return from_bits(r.at);
        }
        return std::nan("");
    }
};

/// Loops A and B side by side on the same steps.
template <class Transport, level L>
struct lockstep {
    using run_type = run<Transport, L>;
    run_type a;
    run_type b;
    std::uint64_t steps = 0;
    std::uint64_t memory_mismatches = 0;  // B updated, and its memory differs from A's at that step
    std::string first_memory_mismatch;
    double max_connected_lag = 0;  // how much older B's robot.connected stamp is than A's
    std::string connected_mismatch;  // robot.connected differs in value
    std::uint64_t isnow_mismatch_steps = 0;  // steps where isnow(robot.connected == true) differs
    std::string first_isnow_mismatch;
    std::uint64_t pending_output_steps = 0;  // B left output pending after an update
    std::uint64_t pending_not_due = 0;       // ... and next_due() did not say "now"

    explicit lockstep(const body::connection_options& o = {}, const sim::server_options& so = {})
        : a(true, o, so), b(false, o, so) {}

    template <class F>
    void both(F&& f) {
        f(a);
        f(b);
    }

    void step() {
        ++steps;
        a.step();
        const bool b_updated = b.step();
        if constexpr (L == level::body) compare_memory(b_updated);
        if (b_updated && b.conn.pending_output() != 0) {
            ++pending_output_steps;
            if (!(b.next_due() <= b.t)) ++pending_not_due;
        }
    }
    void advance(double seconds) {
        const auto n = static_cast<long>(seconds / dt + 0.5);
        for (long i = 0; i != n; ++i) step();
    }
    /// Steps until pred(A) holds (or `seconds` passed); true if it did.
    template <class P>
    bool advance_until(P&& pred, double seconds) {
        const auto n = static_cast<long>(seconds / dt + 0.5);
        for (long i = 0; i != n; ++i) {
            if (pred(a)) return true;
            step();
        }
        return pred(a);
    }
    bool advance_until(body::link_status s, double seconds) {
        return advance_until([s](const run_type& r) { return r.conn.status() == s; }, seconds);
    }

    void compare_memory(bool b_updated) {
        // robot.connected: the same value at every step; its stamp at most a
        // robot cycle (the body's refresh) and one step behind.
        const auto va = a.memory.value(bc::mem::robot_connected);
        const auto vb = b.memory.value(bc::mem::robot_connected);
        if (va != vb && connected_mismatch.empty())
            connected_mismatch = "t=" + std::to_string(a.t) + ": robot.connected A " +
                                 (va ? std::to_string(*va) : std::string{"unset"}) + " / B " +
                                 (vb ? std::to_string(*vb) : std::string{"unset"});
        if (va && vb) {
            const double lag = a.memory.written_at(bc::mem::robot_connected) - b.memory.written_at(bc::mem::robot_connected);
            max_connected_lag = std::max(max_connected_lag, lag);
        }
        // What a behavior's condition on it sees (freshness 0.5 s).
        a.memory.set_now(a.t);
        b.memory.set_now(b.t);
        const auto connected_now = borg::isnow(bc::mem::robot_connected == true);
        if (a.memory.holds(connected_now) != b.memory.holds(connected_now) && isnow_mismatch_steps++ == 0)
            first_isnow_mismatch = "t=" + std::to_string(a.t) + ": isnow(robot.connected == true) A " +
                                   std::to_string(a.memory.holds(connected_now)) + " / B " +
                                   std::to_string(b.memory.holds(connected_now));
        if (!b_updated) return;
        const auto ma = snapshot(a.memory);
        const auto mb = snapshot(b.memory);
        if (ma == mb) return;
        if (memory_mismatches++ == 0) {
            for (std::size_t k = 0; k != ma.size() && k != mb.size(); ++k) {
                if (ma[k] == mb[k]) continue;
                first_memory_mismatch = "t=" + std::to_string(a.t) + ": A " + describe(ma[k]) + " / B " + describe(mb[k]);
                break;
            }
        }
    }

    /// Everything the two runs did is the same.
    void check_same() const {
        CHECK(a.t == b.t);
        CHECK(first_difference(a.statuses, b.statuses) == "");
        CHECK(first_difference(a.messages, b.messages) == "");
        CHECK(first_difference(a.probe.sent, b.probe.sent) == "");
        CHECK(first_difference(a.commands(), b.commands()) == "");
        CHECK(first_difference(a.sips, b.sips) == "");
        CHECK(first_difference(a.decoding, b.decoding) == "");
        CHECK(std::string{a.conn.error()} == std::string{b.conn.error()});
        CHECK(a.conn.status() == b.conn.status());
        const auto& sa = a.conn.stats();
        const auto& sb = b.conn.stats();
        CHECK(sa.packets_sent == sb.packets_sent);
        CHECK(sa.bytes_sent == sb.bytes_sent);
        CHECK(sa.packets_dropped == sb.packets_dropped);
        CHECK(sa.sync_tries == sb.sync_tries);
        CHECK(sa.restarts == sb.restarts);
        CHECK(sa.config_packets == sb.config_packets);
        CHECK(sa.bytes_received == sb.bytes_received);
        CHECK(sa.sip_losses == sb.sip_losses);
        CHECK(sa.motor_stops == sb.motor_stops);
        CHECK(sa.reconnect_attempts == sb.reconnect_attempts);
        CHECK(sa.reconnects == sb.reconnects);
        CHECK(a.bot.odometry().x == b.bot.odometry().x);
        CHECK(a.bot.odometry().th == b.bot.odometry().th);
        CHECK(a.updates == steps);
        CHECK(b.updates < a.updates);
        CHECK(pending_not_due == 0);  // output pending: next_due() says now
        if constexpr (L == level::body) {
            CHECK(first_difference(a.at_sips, b.at_sips) == "");
            CHECK(memory_mismatches == 0);
            CHECK(first_memory_mismatch == "");
            CHECK(connected_mismatch == "");
            CHECK(max_connected_lag <= 0.1 + 1.5 * dt);
            INFO(first_isnow_mismatch);
            CHECK(isnow_mismatch_steps == 0);
        }
    }
};

/// Counts B's and A's updates over a stretch.
struct update_meter {
    std::uint64_t a0, b0, sips0;
    template <class R>
    explicit update_meter(const R& r) : a0(r.a.updates), b0(r.b.updates), sips0(r.a.conn.state().sips) {}
    template <class R>
    void check_sparse(const R& r, std::uint64_t per_sip = 3) const {
        const std::uint64_t a = r.a.updates - a0;
        const std::uint64_t b = r.b.updates - b0;
        const std::uint64_t sips = r.a.conn.state().sips - sips0;
        INFO("updates A " << a << ", B " << b << ", SIPs " << sips);
        CHECK(sips > 0);
        CHECK(b * 5 < a);             // far fewer than at every step
        CHECK(b <= per_sip * sips);   // a SIP's update, its commands' update, a spare
    }
};

bool is_command(const received& r, arcos::command c, std::int16_t value) {
    return r.number == static_cast<std::uint8_t>(c) && r.has_int && r.value == value;
}

/// The three packets a lost link gets (STOP, VEL 0, RVEL 0), in the robot's log from `from`.
bool got_motor_stop(const command_log& log, std::size_t from) {
    bool stop = false, vel = false, rvel = false;
    for (std::size_t i = from; i < log.all.size(); ++i) {
        const auto& r = log.all[i];
        stop = stop || r.number == static_cast<std::uint8_t>(arcos::command::stop);
        vel = vel || is_command(r, arcos::command::vel, 0);
        rvel = rvel || is_command(r, arcos::command::rvel, 0);
    }
    return stop && vel && rvel;
}

template <class Transport, level L>
void start_both(lockstep<Transport, L>& r) {
    r.both([](auto& s) {
        s.conn.start();
        s.note();
    });
}

// ------------------------------------------------------------ the cases

template <level L>
void whole_session() {
    lockstep<plain_link, L> r{{.enable_motors = true}};
    r.both([](auto& s) { s.drive = true; });
    start_both(r);
    REQUIRE(r.advance_until(body::link_status::connected, 5.0));
    r.advance(0.5);  // the CONFIG reply, ENABLE, the first commands
    REQUIRE(r.a.conn.config().has_value());
    const update_meter steady{r};
    r.advance(5.0);
    steady.check_sparse(r);
    CHECK(r.a.conn.status() == body::link_status::connected);
    if constexpr (L == level::body) {
        CHECK(r.a.log.count(arcos::command::vel) >= 45);  // set_velocity at every SIP reached the robot
        CHECK(r.a.bot.odometry().x > 0.3);
    }
    const std::size_t before_goodbye = r.a.log.all.size();
    r.both([](auto& s) {
        s.conn.disconnect();
        s.note();
    });
    r.advance(0.5);
    CHECK(r.a.log.count(arcos::command::close, before_goodbye) == 1);
    CHECK(r.a.conn.status() == body::link_status::closed);
    INFO("updates: A " << r.a.updates << ", B " << r.b.updates);
    CHECK(r.b.updates * 20 < r.a.updates);
    r.check_same();
}

template <level L>
void robot_stops_sending() {
    lockstep<plain_link, L> r{{.enable_motors = true}};
    r.both([](auto& s) { s.drive = true; });
    start_both(r);
    REQUIRE(r.advance_until(body::link_status::connected, 5.0));
    r.advance(1.0);
    const std::size_t mark_a = r.a.log.all.size();
    const std::size_t mark_b = r.b.log.all.size();
    const double muted_at = r.a.t;
    r.both([](auto& s) { s.probe.mute = true; });
    REQUIRE(r.advance_until(body::link_status::sip_lost, 3.0));
    r.advance(1.0);  // STOP, VEL 0, RVEL 0 reach the robot; sip_lost stays
    const double lost_a = r.a.when(body::link_status::sip_lost);
    const double lost_b = r.b.when(body::link_status::sip_lost);
    CHECK(lost_a == lost_b);  // exactly the same time
    CHECK(lost_a - muted_at == doctest::Approx(2.0).epsilon(0.06));
    CHECK(got_motor_stop(r.a.log, mark_a));
    CHECK(got_motor_stop(r.b.log, mark_b));
    CHECK(r.a.conn.stats().motor_stops == 1);
    CHECK(r.b.conn.stats().motor_stops == 1);
    CHECK(r.b.conn.status() == body::link_status::sip_lost);
    // SIPs again: connected again at the same time.
    r.both([](auto& s) { s.probe.mute = false; });
    REQUIRE(r.advance_until(body::link_status::connected, 1.0));
    r.advance(0.5);
    CHECK(r.b.conn.status() == body::link_status::connected);
    INFO("updates: A " << r.a.updates << ", B " << r.b.updates);
    CHECK(r.b.updates * 5 < r.a.updates);
    r.check_same();
}

template <level L>
void handshake_times_out(const body::connection_options& o, const std::string& error, double after) {
    lockstep<plain_link, L> r{o};
    r.both([](auto& s) { s.silent = true; });
    const double began = r.a.t;
    start_both(r);
    REQUIRE(r.advance_until(body::link_status::failed, after + 1.0));
    r.advance(0.5);
    CHECK(std::string{r.a.conn.error()} == error);
    CHECK(std::string{r.b.conn.error()} == error);
    const double failed_a = r.a.when(body::link_status::failed);
    CHECK(failed_a == r.b.when(body::link_status::failed));
    CHECK(failed_a - began == doctest::Approx(after).epsilon(0.01));
    INFO("updates: A " << r.a.updates << ", B " << r.b.updates);
    if constexpr (L == level::connection) {
        // Only the SYNC deadlines (and the whole handshake's) are due.
        CHECK(r.b.updates <= static_cast<std::uint64_t>(after / o.sync_timeout + 0.5) + 2);
    } else {
        CHECK(r.b.updates * 5 < r.a.updates);  // the body's 0.1 s refresh
    }
    r.check_same();
}

template <level L>
void robot_reboots_under_the_link() {
    body::connection_options o{.enable_motors = true};
    o.reconnect = {.enabled = true, .first_delay = 0.1, .max_delay = 0.5, .lost_timeout = 1.0};
    lockstep<plain_link, L> r{o};
    r.both([](auto& s) { s.drive = true; });
    start_both(r);
    REQUIRE(r.advance_until(body::link_status::connected, 5.0));
    r.advance(0.5);
    const double down_at = r.a.t;
    r.both([](auto& s) { s.server.disconnect(); });  // its ARCOS waits for SYNC0 again; the link stays up
    REQUIRE(r.advance_until([](const auto& s) { return s.conn.stats().reconnects == 1 && s.conn.connected(); }, 10.0));
    r.advance(1.0);
    CHECK(r.a.when(body::link_status::reconnecting, down_at) == r.b.when(body::link_status::reconnecting, down_at));
    CHECK(r.a.when(body::link_status::connected, down_at) == r.b.when(body::link_status::connected, down_at));
    CHECK(r.b.conn.stats().reconnects == 1);
    CHECK(r.b.conn.connected());
    INFO("updates: A " << r.a.updates << ", B " << r.b.updates);
    CHECK(r.b.updates * 5 < r.a.updates);
    r.check_same();
}

template <level L>
void link_closed_and_reopened() {
    body::connection_options o{.enable_motors = true};
    o.reconnect = {.enabled = true, .first_delay = 0.1, .max_delay = 0.5, .lost_timeout = 1.0};
    lockstep<reopenable_link, L> r{o};
    r.both([](auto& s) {
        s.drive = true;
        s.conn.transport().refuse = 2;      // the first two attempts fail
        s.conn.transport().dial_polls = 5;  // the third dials for 5 updates
    });
    start_both(r);
    REQUIRE(r.advance_until(body::link_status::connected, 5.0));
    r.advance(0.5);
    const double cut_at = r.a.t;
    r.both([](auto& s) { s.link.disconnect(); });  // the cable is pulled: the client's end closes
    REQUIRE(r.advance_until([](const auto& s) { return s.conn.stats().reconnects == 1 && s.conn.connected(); }, 10.0));
    r.advance(1.0);
    CHECK(r.a.conn.transport().opened == 1);
    CHECK(r.b.conn.transport().opened == 1);
    CHECK(r.a.conn.stats().reconnect_attempts == 3);
    // closed lasts no longer than the update that sees it: the same update begins reconnecting.
    const double reconnecting_at = r.a.when(body::link_status::reconnecting, cut_at);
    CHECK(reconnecting_at - cut_at <= 2 * dt);  // noticed at the next step
    CHECK(reconnecting_at == r.b.when(body::link_status::reconnecting, cut_at));
    CHECK(r.a.when(body::link_status::connected, cut_at) == r.b.when(body::link_status::connected, cut_at));
    CHECK(r.b.conn.connected());
    INFO("updates: A " << r.a.updates << ", B " << r.b.updates);
    CHECK(r.b.updates * 5 < r.a.updates);
    r.check_same();
}

template <level L>
void packet_cut_short(const std::vector<std::uint8_t>& part, std::uint64_t truncated) {
    lockstep<plain_link, L> r{{.enable_motors = true}};
    start_both(r);
    REQUIRE(r.advance_until(body::link_status::connected, 5.0));
    r.advance(0.5);
    r.both([](auto& s) { s.probe.mute = true; });  // no more SIPs: nothing completes the part
    r.advance(0.35);
    const auto t0 = r.a.conn.decoder_stats().truncated;
    const auto s0 = r.a.conn.decoder_stats().skipped_bytes;
    r.both([&part](auto& s) { s.probe.injected.assign(part.begin(), part.end()); });
    r.advance(0.5);
    CHECK(r.a.conn.decoder_stats().truncated - t0 == truncated);
    CHECK(r.b.conn.decoder_stats().truncated - t0 == truncated);
    if (truncated == 0) CHECK(r.a.conn.decoder_stats().skipped_bytes - s0 == part.size());
    r.check_same();  // the decoder's counts changed at the same time (decoding)
}

template <level L>
void output_not_taken_at_once() {
    lockstep<plain_link, L> r{{.enable_motors = true}};
    r.both([](auto& s) {
        s.drive = true;
        s.probe.per_call = 2;  // a UART that takes 2 bytes a call, 3 a millisecond
        s.probe.per_step = 3;
    });
    start_both(r);
    REQUIRE(r.advance_until(body::link_status::connected, 5.0));
    r.advance(3.0);
    CHECK(r.a.conn.status() == body::link_status::connected);
    CHECK(r.pending_output_steps > (L == level::body ? 100u : 5u));  // the case does leave output pending
    if constexpr (L == level::body) CHECK(r.a.log.count(arcos::command::vel) >= 25);
    r.both([](auto& s) {
        s.conn.disconnect();
        s.note();
    });
    r.advance(0.2);
    INFO("updates: A " << r.a.updates << ", B " << r.b.updates << "; B left output pending " << r.pending_output_steps
                       << " times");
    CHECK(r.b.updates * 3 < r.a.updates);
    r.check_same();
}

template <level L>
void robot_left_open() {
    lockstep<plain_link, L> r{{.enable_motors = true}};
    r.both([](auto& s) { s.drive = true; });
    // An earlier client connects and vanishes without CLOSE: the robot goes on sending SIPs.
    r.both([](auto& s) {
        typename std::remove_reference_t<decltype(s)>::connection_type earlier{s.make_transport(), body::manual_clock{&s.t}};
        REQUIRE(earlier.connect([&s] {
            s.link.step(dt);
            s.t += dt;
            s.probe.begin_step();
        }));
    });
    REQUIRE(r.a.t == r.b.t);
    r.advance(0.3);
    start_both(r);
    REQUIRE(r.advance_until(body::link_status::connected, 5.0));
    r.advance(1.0);
    CHECK(r.a.conn.stats().left_open_closes == 1);
    CHECK(r.b.conn.stats().left_open_closes == 1);
    CHECK(r.b.conn.status() == body::link_status::connected);
    r.check_same();
}

template <level L>
void no_config_reply() {
    lockstep<plain_link, L> r{{.enable_motors = true}};
    start_both(r);
    // From OPEN on, nothing comes back until the handshake gave up on CONFIG.
    REQUIRE(r.advance_until([](const auto& s) { return s.conn.phase() == body::handshake_phase::config; }, 5.0));
    r.both([](auto& s) { s.probe.mute = true; });
    REQUIRE(r.advance_until(body::link_status::connected, 2.0));
    r.both([](auto& s) { s.probe.mute = false; });
    r.advance(1.0);
    CHECK_FALSE(r.a.conn.config().has_value());
    CHECK(r.a.conn.stats().sent_of(arcos::command::config) >= 4);  // every 0.2 s for 1 s
    CHECK(r.a.conn.stats().sent_of(arcos::command::config) == r.b.conn.stats().sent_of(arcos::command::config));
    CHECK(r.b.conn.status() == body::link_status::connected);
    r.check_same();
}

std::vector<std::uint8_t> half_a_sip() {
    const auto p = arcos::encode_sip({}, arcos::p3dx_sh).pkt;
    const auto w = p.wire();
    return {w.begin(), w.begin() + static_cast<long>(w.size() / 2)};
}

}  // namespace

TEST_CASE("next_due: a whole session (handshake with CONFIG, SIPs and commands, goodbye) side by side") {
    SUBCASE("body_controller") { whole_session<level::body>(); }
    SUBCASE("pioneer_connection") { whole_session<level::connection>(); }
}

TEST_CASE("next_due: a robot that stops sending SIPs: sip_lost and the motor stop at the same time") {
    SUBCASE("body_controller") { robot_stops_sending<level::body>(); }
    SUBCASE("pioneer_connection") { robot_stops_sending<level::connection>(); }
}

TEST_CASE("next_due: a handshake that times out fails with the same message at the same time") {
    const std::string five_tries = "cannot connect to in-process simulator: no answer to SYNC0 after 5 tries";
    const std::string bounded = "cannot connect to in-process simulator: the handshake did not finish within 3.0 s";
    const body::connection_options long_tries{.sync_timeout = 1.0, .max_tries = 100, .connect_timeout = 3.0};
    SUBCASE("body_controller, 5 tries") { handshake_times_out<level::body>({}, five_tries, 5.0); }
    SUBCASE("pioneer_connection, 5 tries") { handshake_times_out<level::connection>({}, five_tries, 5.0); }
    SUBCASE("body_controller, connect_timeout") { handshake_times_out<level::body>(long_tries, bounded, 3.0); }
    SUBCASE("pioneer_connection, connect_timeout") { handshake_times_out<level::connection>(long_tries, bounded, 3.0); }
}

TEST_CASE("next_due: the reconnect policy side by side") {
    SUBCASE("a robot that reboots under the link, body_controller") { robot_reboots_under_the_link<level::body>(); }
    SUBCASE("a robot that reboots under the link, pioneer_connection") {
        robot_reboots_under_the_link<level::connection>();
    }
    SUBCASE("the link closed and opened again, body_controller") { link_closed_and_reopened<level::body>(); }
    SUBCASE("the link closed and opened again, pioneer_connection") { link_closed_and_reopened<level::connection>(); }
}

TEST_CASE("next_due: a packet cut short is given up at the same time (the decoder's timeout)") {
    SUBCASE("half a SIP, body_controller") { packet_cut_short<level::body>(half_a_sip(), 1); }
    SUBCASE("half a SIP, pioneer_connection") { packet_cut_short<level::connection>(half_a_sip(), 1); }
    SUBCASE("a header and its count, pioneer_connection") { packet_cut_short<level::connection>({0xFA, 0xFB, 0x20}, 1); }
    SUBCASE("a lone 0xFA, pioneer_connection") { packet_cut_short<level::connection>({0xFA}, 0); }
}

TEST_CASE("next_due: output the transport does not take at once is due now until it is out") {
    SUBCASE("body_controller") { output_not_taken_at_once<level::body>(); }
    SUBCASE("pioneer_connection") { output_not_taken_at_once<level::connection>(); }
}

TEST_CASE("next_due: a robot left open by an earlier client (CLOSE, the drain, the handshake again) side by side") {
    SUBCASE("body_controller") { robot_left_open<level::body>(); }
    SUBCASE("pioneer_connection") { robot_left_open<level::connection>(); }
}

TEST_CASE("next_due: no CONFIG reply: CONFIG asked again and the handshake finished at the same times") {
    SUBCASE("body_controller") { no_config_reply<level::body>(); }
    SUBCASE("pioneer_connection") { no_config_reply<level::connection>(); }
}
