// robot.sonar (config/pioneer.config's float[16]) from the simulated
// Pioneer: each element is disc i's range as the SIP carried it, stamped by
// the SIP that carried it, and conditions on elements see the simulator's
// walls; the four nearest-obstacle keys agree with the discs of their group.
#include <algorithm>
#include <cmath>
#include <cstddef>

#include <doctest/doctest.h>

#include "behaviors.hpp"
#include "borg/body/arcos/robot_params.hpp"
#include "borg/body/arcos/sip_encoder.hpp"
#include "borg/body/robot_memory.hpp"
#include "borg/memory.hpp"
#include "client_test_util.hpp"

using namespace client_test;

namespace {

void run(sim_rig& r, double dt) {
    const int n = static_cast<int>(dt / 0.01 + 0.5);
    for (int i = 0; i != n; ++i) {
        r.step(0.01);
        r.conn.update();
    }
}

/// Runs until the client has a SIP it has not had, at most `limit` seconds.
bool next_sip(sim_rig& r, double limit = 1.0) {
    const auto before = r.conn.state().sips;
    for (double waited = 0; waited < limit; waited += 0.01) {
        r.step(0.01);
        r.conn.update();
        if (r.conn.state().sips != before) return true;
    }
    return false;
}

}  // namespace

static_assert(bc::keys::robot_sonar::extent == 16);
static_assert(std::is_same_v<bc::keys::robot_sonar::type, double>);

TEST_CASE("robot.sonar: each disc's range from the simulated Pioneer, a wall ahead and one to the left") {
    sim_rig r{{.enable_motors = true}};
    REQUIRE(r.world.add_wall({{1.2, -3.0}, {1.2, 3.0}}));   // ahead, 1.2 m from the centre
    REQUIRE(r.world.add_wall({{-3.0, 0.8}, {3.0, 0.8}}));   // to the left, 0.8 m
    REQUIRE(r.connect());
    borg::memory<bc::memory_schema> m;
    run(r, 1.0);
    body::write_robot_state(m, r.conn.state(), r.t);
    m.set_now(r.t);

    const auto& s = r.conn.state();
    REQUIRE(r.bot.sonar_count() == 16);
    for (std::size_t i = 0; i != 16; ++i) {
        CAPTURE(i);
        REQUIRE(m.value(bc::mem::robot_sonar, i).has_value());
        CHECK(*m.value(bc::mem::robot_sonar, i) == s.sip.sonar[i].range);  // as decoded
        CHECK(*m.value(bc::mem::robot_sonar, i) == doctest::Approx(r.bot.sonar_range(i)).epsilon(0.01));  // as simulated
        CHECK(m.written_at(bc::mem::robot_sonar, i) > r.t - 0.5);
    }
    // Discs 3 and 4 look ahead (+10, -10 degrees), disc 0 left (+90), disc 11 back (-170).
    CHECK(*m.value(bc::mem::robot_sonar, 3) < 1.2);
    CHECK(*m.value(bc::mem::robot_sonar, 0) < 0.8);
    CHECK(*m.value(bc::mem::robot_sonar, 11) > 4.0);
    CHECK(m.holds(borg::isnow(bc::mem::robot_sonar[borg::index<3>] < 1.2)));
    CHECK(m.holds(borg::isnow(bc::mem::robot_sonar[borg::index<0>] < 0.8)));
    CHECK_FALSE(m.holds(borg::isnow(bc::mem::robot_sonar[borg::index<11>] < 1.2)));

    // The nearest per group: the smallest range of the discs of that group.
    double nearest[4] = {1e9, 1e9, 1e9, 1e9};
    for (std::size_t i = 0; i != 16; ++i) {
        const auto g = static_cast<std::size_t>(body::group_of(arcos::p3dx_sh.sonar[i]));
        nearest[g] = std::min(nearest[g], *m.value(bc::mem::robot_sonar, i));
    }
    CHECK(*m.value<"sonar.front">() == nearest[static_cast<std::size_t>(body::sonar_group::front)]);
    CHECK(*m.value<"sonar.left">() == nearest[static_cast<std::size_t>(body::sonar_group::left)]);
    CHECK(*m.value<"sonar.right">() == nearest[static_cast<std::size_t>(body::sonar_group::right)]);
    CHECK(*m.value<"sonar.rear">() == nearest[static_cast<std::size_t>(body::sonar_group::rear)]);
    CHECK(*m.value<"sonar.front">() < 1.2);
    CHECK(*m.value<"sonar.left">() < 0.8);
    CHECK(m.refused_writes() == 0);

    // Stale 0.5 s after the last write: m.isnow of an element no longer holds.
    m.set_now(m.written_at(bc::mem::robot_sonar, 3) + 0.6);
    CHECK_FALSE(m.holds(borg::isnow(bc::mem::robot_sonar[borg::index<3>] < 1.2)));
}

TEST_CASE("robot.sonar: a SIP with only some discs stamps only their elements") {
    // A SIP count limit that leaves room for five readings: the simulator
    // sends the discs in turn, five per SIP.
    sim::server_options so;
    std::size_t limit = 0;
    while (arcos::max_sonar_per_sip(so.layout, limit) < 5) ++limit;
    REQUIRE(arcos::max_sonar_per_sip(so.layout, limit) == 5);
    so.sip_limit = limit;
    sim_rig r{{.enable_motors = true}, so};
    REQUIRE(r.connect());
    borg::memory<bc::memory_schema> m;
    REQUIRE(next_sip(r));
    body::write_robot_state(m, r.conn.state(), r.t);
    const double first = r.t;

    std::size_t written = 0;
    for (std::size_t i = 0; i != 16; ++i) {
        CAPTURE(i);
        const bool read = r.conn.state().sip.sonar[i].fresh;
        CHECK(m.value(bc::mem::robot_sonar, i).has_value() == read);
        CHECK((m.written_at(bc::mem::robot_sonar, i) == first) == read);
        if (!read) CHECK(m.written_at(bc::mem::robot_sonar, i) == borg::never);
        written += read;
    }
    CHECK(written == 5);

    // The next SIP carries the next five: the first five keep their stamp.
    REQUIRE(next_sip(r));
    body::write_robot_state(m, r.conn.state(), r.t);
    std::size_t older = 0, newer = 0;
    for (std::size_t i = 0; i != 16; ++i) {
        older += m.written_at(bc::mem::robot_sonar, i) == first;
        newer += m.written_at(bc::mem::robot_sonar, i) == r.t;
    }
    CHECK(older == 5);
    CHECK(newer == 5);
    // Element by element freshness: a term on a disc not read yet is not "now".
    m.set_now(r.t);
    std::size_t never_read = 16;
    for (std::size_t i = 0; i != 16; ++i)
        if (!m.value(bc::mem::robot_sonar, i)) never_read = i;
    REQUIRE(never_read != 16);
    CHECK(m.written_at(bc::mem::robot_sonar, never_read) == borg::never);
}

// A schema whose robot.sonar has fewer elements than the robot has discs:
// the discs beyond it are ignored; one with more: the elements beyond the
// robot's discs are never written.
namespace sonar_sizes {
struct sonar4 {
    static constexpr std::string_view name = "robot.sonar";
    using type = double;
    static constexpr std::size_t extent = 4;
    static constexpr double freshness = 0.5;
    static constexpr std::size_t index = 0;
};
struct sonar20 {
    static constexpr std::string_view name = "robot.sonar";
    using type = double;
    static constexpr std::size_t extent = 20;
    static constexpr double freshness = 0.5;
    static constexpr std::size_t index = 0;
};
struct schema4 {
    using keys = borg::type_list<sonar4>;
};
struct schema20 {
    using keys = borg::type_list<sonar20>;
};
}  // namespace sonar_sizes

TEST_CASE("robot.sonar: fewer elements than discs, or more") {
    sim_rig r{{.enable_motors = true}};
    REQUIRE(r.connect());
    run(r, 0.5);
    borg::memory<sonar_sizes::schema4> m4;
    borg::memory<sonar_sizes::schema20> m20;
    body::write_robot_state(m4, r.conn.state(), r.t);
    body::write_robot_state(m20, r.conn.state(), r.t);
    for (std::size_t i = 0; i != 4; ++i) CHECK(m4.value(sonar_sizes::sonar4{}, i).has_value());
    for (std::size_t i = 0; i != 16; ++i) CHECK(m20.value(sonar_sizes::sonar20{}, i).has_value());
    for (std::size_t i = 16; i != 20; ++i) {
        CHECK_FALSE(m20.value(sonar_sizes::sonar20{}, i).has_value());
        CHECK(m20.written_at(sonar_sizes::sonar20{}, i) == borg::never);
    }
    CHECK(m4.refused_writes() == 0);
    CHECK(m20.refused_writes() == 0);
}
