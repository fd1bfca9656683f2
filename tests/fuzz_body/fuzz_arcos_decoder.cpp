// libFuzzer target for the ARCOS stream decoder and the packet readers
// behind it (borg/body/arcos).
//
// Input: one control byte, then the byte stream. The control byte picks the
// known types (all, or a client's) and seeds how the stream is cut into
// feeds and how much time passes between them (sometimes more than the
// timeout). The stream is decoded three ways: in those pieces, a byte at a
// time with the same times, and whole at the first piece's time. Then:
// - every packet delivered is a well-formed packet of a known type, no
//   longer than 258 bytes, and the writer rebuilds it byte for byte;
// - the decoder never holds 258 bytes between calls;
// - pieces and bytes give the same packets and the same counts;
// - after a long pause the decoder holds nothing and a PULSE comes through;
// - each packet survives every reader (SIP, command, SYNC2 reply, CONFIG)
//   with results that fit inside it.
// Any failed invariant aborts, and libFuzzer keeps the input.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "borg/body/arcos/commands.hpp"
#include "borg/body/arcos/config_packet.hpp"
#include "borg/body/arcos/decoder.hpp"
#include "borg/body/arcos/identity.hpp"
#include "borg/body/arcos/odometry.hpp"
#include "borg/body/arcos/sip.hpp"
#include "borg/body/arcos/sip_encoder.hpp"

namespace arcos = borg::body::arcos;

namespace {

[[noreturn]] void invariant_failed(const char* what) {
    std::fprintf(stderr, "fuzz_arcos_decoder: invariant failed: %s\n", what);
    std::abort();
}

void expect(bool ok, const char* what) {
    if (!ok) invariant_failed(what);
}

struct rng {
    std::uint64_t state;
    std::uint64_t next() {
        std::uint64_t z = (state += 0x9E3779B97F4A7C15ull);
        z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
        z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
        return z ^ (z >> 31);
    }
};

using packets = std::vector<std::vector<std::uint8_t>>;

bool inside(arcos::byte_span part, arcos::byte_span whole) {
    if (part.empty()) return true;
    return part.data() >= whole.data() && part.data() + part.size() <= whole.data() + whole.size();
}

/// Every reader on one packet; none may step outside it.
void read_all_ways(arcos::packet_view p) {
    arcos::robot_state s;
    arcos::odometry odo;
    for (const arcos::robot_params* params : arcos::known_params) {
        const auto status = arcos::decode_sip(p, *params, s);
        if (status == arcos::sip_status::ok) {
            expect(arcos::is_sip_type(p.type()), "decoded a SIP that is not one");
            expect(19u + 3u * s.sonar_count <= p.data().size(), "more sonar than bytes");
            expect(s.tail_fields <= arcos::sip_tail_count, "tail fields");
            expect(s.th > -3.15 && s.th <= 3.15, "heading out of range");
            const auto pose = odo.update(s, *params);
            expect(pose.x == pose.x && pose.y == pose.y, "odometry NaN");
        }
    }
    const auto c = arcos::parse_command(p);
    expect(c.number == p.type(), "command number");
    expect(inside(c.text_bytes, p.data()), "command text outside the packet");
    expect(c.text_bytes.size() <= 255, "command text too long");
    (void)arcos::vel2_of(c);
    (void)arcos::seto_pose(c);
    (void)arcos::sim_set_pose_of(c);
    if (const auto who = arcos::parse_sync2_reply(p)) {
        const auto in = [&](std::string_view t) {
            return inside(arcos::byte_span{reinterpret_cast<const std::uint8_t*>(t.data()), t.size()}, p.data());
        };
        expect(in(who->name) && in(who->robot_class) && in(who->subclass), "SYNC2 strings outside the packet");
        (void)arcos::find_params(who->subclass);
    }
    if (const auto cfg = arcos::parse_config(p)) {
        expect(p.type() == 0x20, "CONFIG of another type");
        expect(cfg->optional_fields <= 21, "CONFIG optional fields");
    }
}

struct result {
    packets got;
    arcos::decoder_stats stats;
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    if (size == 0) return 0;
    const std::uint8_t control = data[0];
    const arcos::byte_span stream{data + 1, size - 1};
    const arcos::type_set known = (control & 1) ? arcos::client_packet_types() : arcos::type_set::all();

    // The plan: pieces of 0-63 bytes, each with its time.
    struct piece {
        std::size_t at, n;
        double t;
    };
    std::vector<piece> plan;
    rng r{control * 0x100000001ull + size};
    double t = 0;
    for (std::size_t at = 0; at < stream.size();) {
        const std::size_t n = std::min<std::size_t>(stream.size() - at, r.next() % 64);
        const auto gap = r.next() % 8;
        t += gap == 0 ? 0.25 : gap == 1 ? 0.099 : 0.001;
        plan.push_back({at, n, t});
        at += n;
    }

    const auto decode_with = [&](auto&& feed_plan) {
        result out;
        arcos::decoder d{known};
        const auto on_packet = [&](arcos::packet_view p) {
            expect(p.size() <= arcos::max_packet_size, "packet longer than 258 bytes");
            expect(arcos::packet_view::from_wire(p.wire()).has_value(), "delivered a bad packet");
            expect(known.contains(p.type()), "delivered an unknown type");
            const auto again = arcos::packet_writer{p.type(), 255}.bytes(p.data()).finish();
            expect(again && again->wire().size() == p.size(), "writer cannot rebuild the packet");
            for (std::size_t i = 0; i != p.size(); ++i) {
                expect(again->wire()[i] == p.wire()[i], "writer rebuilds other bytes");
            }
            out.got.emplace_back(p.wire().begin(), p.wire().end());
            read_all_ways(p);
        };
        feed_plan(d, on_packet);
        expect(d.buffered() < arcos::max_packet_size, "buffer full between calls");
        expect(d.stats().packets == out.got.size(), "packets counted and delivered differ");
        // Resync: after a long pause nothing is held and a PULSE comes through.
        d.poll(t + 10.0, on_packet);
        expect(d.buffered() == 0, "bytes held after the timeout");
        const std::size_t before = out.got.size();
        const auto pulse = arcos::cmd::pulse();
        d.feed(pulse.wire(), t + 10.0, on_packet);
        expect(out.got.size() == before + 1 && out.got.back().size() == pulse.size(), "no resync");
        out.stats = d.stats();
        return out;
    };

    const result pieces = decode_with([&](arcos::decoder& d, auto& on_packet) {
        for (const auto& p : plan) {
            d.feed(stream.subspan(p.at, p.n), p.t, on_packet);
            expect(d.buffered() < arcos::max_packet_size, "buffer full between calls");
        }
    });
    const result bytes = decode_with([&](arcos::decoder& d, auto& on_packet) {
        for (const auto& p : plan) {
            for (std::size_t i = 0; i != p.n; ++i) d.feed(stream[p.at + i], p.t, on_packet);
            if (p.n == 0) d.poll(p.t, on_packet);
        }
    });
    expect(pieces.got == bytes.got, "pieces and bytes give different packets");
    expect(pieces.stats == bytes.stats, "pieces and bytes count differently");

    const result whole = decode_with([&](arcos::decoder& d, auto& on_packet) {
        d.feed(stream, 0.0, on_packet);
        expect(d.stats().truncated == 0, "truncated without a pause");
    });
    expect(whole.got.size() >= whole.stats.packets, "packets lost");

    // The input as a single packet, and as the numbers of a SIP to encode.
    if (const auto v = arcos::packet_view::from_wire(arcos::byte_span{data, size})) read_all_ways(*v);
    if (size >= 17) {
        arcos::robot_report rep;
        const auto f = [&](std::size_t i) { return static_cast<double>(static_cast<std::int8_t>(data[i])); };
        rep.x = f(1) * 1e3;
        rep.y = f(2) * 0.37;
        rep.th = f(3) * 0.9;
        rep.left_vel = f(4) * 0.05;
        rep.right_vel = f(5) * 0.05;
        rep.rot_vel = f(6) * 0.1;
        rep.battery = data[7] * 0.2;
        rep.front_bumpers = data[8];
        rep.rear_bumpers = data[9];
        rep.grip_state = data[10];
        std::vector<arcos::sonar_out> sonar;
        for (std::size_t i = 0; i != data[11] % 80; ++i) {
            sonar.push_back({static_cast<std::uint8_t>(i), f(12 + i % 4) * 0.05});
        }
        const auto layout = static_cast<arcos::sip_layout>(std::min<int>(14, data[16] % 16));
        const std::size_t limit = 20 + data[16] % 240;
        const auto sip = arcos::encode_sip(rep, arcos::p3dx_sh, sonar, layout, limit);
        if (!sip.pkt.empty()) {
            expect(sip.pkt.wire()[2] <= limit, "SIP over its limit");
            expect(sip.sonar_sent <= sonar.size(), "more sonar sent than given");
            arcos::robot_state s;
            expect(arcos::decode_sip(sip.pkt.view(), arcos::p3dx_sh, s) == arcos::sip_status::ok,
                   "encoded SIP does not decode");
            expect(s.sonar_count == sip.sonar_sent, "sonar count");
        }
    }
    return 0;
}
