// The scaling benchmark's same-semantics baseline (same_semantics_graph of
// benchmarks/scaling/make_scaling.py) is borg's semantics, for one shape
// (compiled once per shape with BORG_SCALING_NAMESPACE, BORG_SCALING_HEADER,
// BORG_SCALING_GRAPH and BORG_SCALING_SHAPE set; the graphs have short
// timeouts, so that they pass): borg's executive and the baseline get the
// same writes, start/stop calls and tick times, and after every tick each
// instance's status and failed flag must be the same.
#include BORG_SCALING_HEADER
#include BORG_SCALING_GRAPH

#include <array>
#include <charconv>
#include <cstdint>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <string_view>

#include <doctest/doctest.h>

#include <borg/executive.hpp>

namespace {

namespace graph = BORG_SCALING_NAMESPACE;
using baseline = graph::same_semantics_graph;
using bst = baseline::st;
constexpr std::uint32_t n = baseline::n;

bst baseline_status(borg::status s) {
    switch (s) {
        case borg::status::idle: return bst::idle;
        case borg::status::running: return bst::running;
        case borg::status::finished: return bst::finished;
        case borg::status::stopped: return bst::stopped;
    }
    return bst::idle;
}
const char* name_of(bst s) {
    switch (s) {
        case bst::idle: return "idle";
        case bst::running: return "running";
        case bst::finished: return "finished";
        case bst::stopped: return "stopped";
    }
    return "?";
}

/// The node an instance name names: node_0 is the root, cK child node K.
std::uint32_t node_of(std::string_view name) {
    if (name == "node_0") return 0;
    std::uint32_t k = n;
    if (name.size() > 1 && name[0] == 'c') std::from_chars(name.data() + 1, name.data() + name.size(), k);
    return k;
}

/// Each instance's status and failed flag as borg's trace events tell them
/// (also for the instances of a run that ended, which borg no longer keeps).
struct event_statuses {
    std::array<bst, n> status{};
    std::array<bool, n> failed{};
    void renew_below(std::uint32_t i) {
        for (std::uint32_t c = baseline::nodes[i].first_child; c < baseline::nodes[i].end_child; ++c) {
            status[c] = bst::idle;
            failed[c] = false;
            renew_below(c);
        }
    }
};
struct status_observer {
    event_statuses* out = nullptr;
    void on_event(const borg::trace_event& e) noexcept {
        const std::uint32_t i = node_of(e.name);
        if (i >= n) return;
        switch (e.kind) {
            case borg::trace_event::start:
                out->status[i] = bst::running;
                out->failed[i] = false;
                out->renew_below(i);
                break;
            case borg::trace_event::finish: out->status[i] = bst::finished; break;
            case borg::trace_event::stop: out->status[i] = bst::stopped; break;
            case borg::trace_event::failure:
            case borg::trace_event::exception: out->failed[i] = true; break;
            default: break;
        }
    }
};

struct coverage {
    std::array<std::uint64_t, 4> status{};
    std::uint64_t failed = 0, compared = 0;
};

struct pair_of_graphs {
    borg::no_body body;
    event_statuses events;
    borg::executive<graph::node_0, borg::no_body, status_observer> exec{body, status_observer{&events}};
    baseline base;
    coverage* cov = nullptr;
    std::string where;

    void write_sensor(std::uint32_t k, double v, double t) {
        graph::write_sensor(exec.memory(), k, v, t);
        base.write_sensor(k, v, t);
    }
    void write_flag(std::uint32_t k, bool v, double t) {
        graph::write_flag(exec.memory(), k, v, t);
        base.write_flag(k, v, t);
    }
    void start() {
        exec.start({});
        base.start();
    }
    void stop() {
        exec.stop();
        base.stop();
    }

    bool tick(double now, std::uint64_t k) {
        exec.tick(now);
        base.tick(now);
        std::array<bool, n> seen{};
        std::ostringstream what;
        exec.for_each_instance([&](const borg::instance_info& info) {
            const std::uint32_t i = node_of(info.name);
            if (i >= n) {
                what << "borg has an instance named " << info.name << "; ";
                return;
            }
            seen[i] = true;
            const bst es = baseline_status(info.status);
            if (es != events.status[i] || info.failed != events.failed[i])
                what << "node " << i << ": borg " << name_of(es) << (info.failed ? " failed" : "") << ", by its events "
                     << name_of(events.status[i]) << (events.failed[i] ? " failed" : "") << "; ";
        });
        for (std::uint32_t i = 0; i < n; ++i) {
            const bst bs = base.status_of(i);
            const bool bf = base.failed(i);
            // borg keeps the children of a running instance only: then the parent must not run
            if (!seen[i] && i != 0 && base.status_of(baseline::nodes[i].parent) == bst::running)
                what << "node " << i << ": borg no longer has it, the baseline's parent is running; ";
            if (bs != events.status[i] || bf != events.failed[i]) {
                what << "node " << i << ": borg " << name_of(events.status[i]) << (events.failed[i] ? " failed" : "")
                     << (seen[i] ? "" : " (by its events)") << ", baseline " << name_of(bs) << (bf ? " failed" : "")
                     << "; ";
            } else if (cov != nullptr) {
                ++cov->compared;
                ++cov->status[static_cast<std::size_t>(bs)];
                cov->failed += bf ? 1 : 0;
            }
        }
        if (what.str().empty()) return true;
        std::ostringstream when;
        when << BORG_SCALING_SHAPE << " N = " << n << ", " << where << ", tick " << k << " at t = " << now << " ("
             << std::hexfloat << now << ")";
        FAIL_CHECK(when.str() << ": " << what.str());
        return false;
    }
};

void random_sequence(std::uint64_t seed, coverage& cov) {
    std::mt19937_64 rng(seed);
    const auto uniform = [&](double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng); };
    const auto chance = [&](double p) { return uniform(0, 1) < p; };
    const auto pick = [&](std::initializer_list<double> v) {
        return *(v.begin() + std::uniform_int_distribution<std::size_t>(0, v.size() - 1)(rng));
    };
    const double write_p = pick({0.02, 0.1, 0.5, 1.0});
    const double high_p = pick({0.0, 0.01, 0.05, 0.3});      // a sensor above 100 (postconditions)
    const double negative_p = pick({0.0, 0.02, 0.1, 0.5});  // below 0 (exceptions; preconditions fail)
    const double flag_p = pick({0.1, 0.5, 0.9});
    const double stale_p = pick({0.0, 0.1, 0.3});
    const double dt = pick({0.01, 0.05, 0.2});

    pair_of_graphs g;
    g.cov = &cov;
    g.where = "random sequence " + std::to_string(seed);
    double t = pick({0.0, 3.0, 1.0e5 + 0.3});
    g.start();
    const auto stamp = [&] {
        if (!chance(stale_p)) return t;
        const double r = uniform(0, 1);
        if (r < 0.1) return t + uniform(0, 0.3);
        if (r < 0.3) return t - baseline::freshness;
        return t - uniform(0, 1.0);
    };
    for (std::uint64_t k = 0; k < 400; ++k) {
        for (std::uint32_t key = 0; key < 8; ++key) {
            if (chance(write_p)) {
                const double r = uniform(0, 1);
                double v = r < high_p ? pick({100.0, std::nextafter(100.0, 200.0), uniform(100, 150)})
                           : r < high_p + negative_p ? pick({-1e-300, uniform(-10, 0)})
                                                     : pick({0.0, uniform(0, 100)});
                if (chance(0.01)) v = std::numeric_limits<double>::quiet_NaN();
                g.write_sensor(key, v, stamp());
            }
            if (chance(write_p)) g.write_flag(key, chance(flag_p), stamp());
        }
        if (chance(0.005)) g.stop();
        if (chance(0.01) || (g.base.status_of(0) != bst::running && chance(0.05))) g.start();
        if (chance(0.003) && !g.tick(std::numeric_limits<double>::quiet_NaN(), k)) return;
        if (!g.tick(t, k)) return;
        const double r = uniform(0, 1);
        if (r < 0.01) t -= uniform(0, 0.3);
        else if (r < 0.03) continue;
        else t += r < 0.1 ? uniform(0, 3 * dt) : dt;
    }
}

}  // namespace

TEST_CASE("scaling " BORG_SCALING_SHAPE ": same semantics on the benchmark's perception") {
    pair_of_graphs g;
    g.where = "the benchmark's perception";
    double t = 0;
    std::uint64_t i = 0;
    for (std::uint32_t k = 0; k < 8; ++k) {
        g.write_sensor(k, graph::sensor_value(i, k), t);
        g.write_flag(k, graph::flag_value(i, k), t);
    }
    g.start();
    REQUIRE(g.tick(t, i));
    CHECK(g.base.running() == static_cast<int>(n));
    for (; i < 2000; ++i) {
        t += 0.01;
        if (i % 4 == 0)
            for (std::uint32_t k = 0; k < 8; ++k) {
                g.write_sensor(k, graph::sensor_value(i, k), t);
                g.write_flag(k, graph::flag_value(i, k), t);
            }
        REQUIRE(g.tick(t, i));
    }
}

TEST_CASE("scaling " BORG_SCALING_SHAPE ": same semantics on random perception, 300 sequences") {
    coverage cov;
    for (std::uint64_t seed = 1; seed <= 300; ++seed) random_sequence(seed, cov);
    CHECK(cov.compared > 100'000);
    for (std::size_t s = 0; s < 4; ++s) {
        CAPTURE(s);
        CHECK(cov.status[s] > 0);
    }
    CHECK(cov.failed > 0);
}
