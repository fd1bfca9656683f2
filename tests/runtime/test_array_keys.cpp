// Array memory keys (arrays.config, generated as namespace ak): each
// element written, read and stamped on its own; an index outside the array
// refused at a write and read as never written; conditions that index by a
// literal, a parameter and an int key, through the memory and the executive.
#include "arrays.hpp"

#include <array>
#include <cmath>
#include <span>
#include <type_traits>

#include <borg/condition.hpp>
#include <borg/executive.hpp>
#include <borg/memory.hpp>

#include <doctest/doctest.h>

struct ak::watch_1 {};
struct ak::by_key_1 {};
struct ak::parent_1 {};

namespace {

using memory_type = borg::memory<ak::memory_schema>;

static_assert(ak::keys::robot_sonar::extent == 8);
static_assert(std::is_same_v<ak::keys::robot_sonar::type, double>);
static_assert(std::is_same_v<ak::keys::door_open::type, bool>);
static_assert(std::is_same_v<ak::keys::bin_count::type, std::int64_t>);
static_assert(std::is_same_v<ak::keys::seen_at::type, ak::place>);
static_assert(borg::array_key<ak::keys::robot_sonar> && !borg::array_key<ak::keys::which>);
static_assert(borg::key_extent_v<ak::keys::bin_count> == 4 && borg::key_extent_v<ak::keys::which> == 0);

// The conditions the C++ DSL builds, with the same rules as borg-gen's.
constexpr auto near2 = borg::isnow(ak::mem::robot_sonar[borg::index<2>] < 0.4);
constexpr auto near_which = borg::isnow(ak::mem::robot_sonar[ak::mem::which] < 0.4);
constexpr auto ever_near0 = borg::wasever(ak::mem::robot_sonar[borg::index<0>] < 0.1);
static_assert(std::is_same_v<borg::expr::value_type_of_t<decltype(ak::mem::robot_sonar[borg::index<2>])>, double>);
static_assert(borg::expr::keys_read_t<decltype(near_which)>::size == 2);  // the array and the index key
static_assert(!borg::expr::reads_parameter_v<decltype(near2)>);
static_assert(borg::expr::reads_parameter_v<decltype(ak::watch::postcondition.expression)>);
// The element is known by its type: a condition holds no index value.
static_assert(std::is_empty_v<decltype(ak::mem::robot_sonar[borg::index<7>])>);

}  // namespace

TEST_CASE("array key: each element is written, read and stamped on its own") {
    memory_type m;
    CHECK_FALSE(m.value(ak::mem::robot_sonar, 0).has_value());
    CHECK(m.written_at(ak::mem::robot_sonar, 0) == borg::never);

    CHECK(m.write(ak::mem::robot_sonar, 2, 0.3, 1.0) == borg::write_status::ok);
    CHECK(m.write(ak::mem::robot_sonar, std::size_t{5}, 1.5f, 2.0) == borg::write_status::ok);
    REQUIRE(m.value(ak::mem::robot_sonar, 2).has_value());
    CHECK(*m.value(ak::mem::robot_sonar, 2) == doctest::Approx(0.3));
    CHECK(*m.value(ak::mem::robot_sonar, 5) == doctest::Approx(1.5));
    CHECK(m.written_at(ak::mem::robot_sonar, 2) == 1.0);
    CHECK(m.written_at(ak::mem::robot_sonar, 5) == 2.0);
    for (int i : {0, 1, 3, 4, 6, 7}) {
        CAPTURE(i);
        CHECK_FALSE(m.value(ak::mem::robot_sonar, i).has_value());
        CHECK(m.written_at(ak::mem::robot_sonar, i) == borg::never);
    }
    CHECK(m.refused_writes() == 0);

    SUBCASE("an index outside the array is refused and counted; reading it is never written") {
        CHECK(m.write(ak::mem::robot_sonar, 8, 0.1, 3.0) == borg::write_status::refused_index_out_of_range);
        CHECK(m.write(ak::mem::robot_sonar, -1, 0.1, 3.0) == borg::write_status::refused_index_out_of_range);
        CHECK(m.refused_writes() == 2);
        CHECK(m.last_refusal() == borg::write_status::refused_index_out_of_range);
        CHECK(borg::to_string(m.last_refusal()) == "refused: index outside the array key");
        CHECK_FALSE(m.value(ak::mem::robot_sonar, 8).has_value());
        CHECK_FALSE(m.value(ak::mem::robot_sonar, -1).has_value());
        CHECK(m.written_at(ak::mem::robot_sonar, 8) == borg::never);
        CHECK(m.written_at(ak::mem::robot_sonar, -5) == borg::never);
        CHECK(*m.value(ak::mem::robot_sonar, 2) == doctest::Approx(0.3));  // the others unchanged
    }
    SUBCASE("a NaN into a float element is refused, the old value stays") {
        CHECK(m.write(ak::mem::robot_sonar, 2, std::nan(""), 3.0) == borg::write_status::refused_nan);
        CHECK(*m.value(ak::mem::robot_sonar, 2) == doctest::Approx(0.3));
        CHECK(m.written_at(ak::mem::robot_sonar, 2) == 1.0);
        CHECK(m.refused_writes() == 1);
    }
    SUBCASE("a whole-array write: elements 0.. of a std::array, a std::span or a C array") {
        const std::array<double, 8> all{1, 2, 3, 4, 5, 6, 7, 8};
        CHECK(m.write(ak::mem::robot_sonar, all, 4.0) == borg::write_status::ok);
        for (int i = 0; i != 8; ++i) {
            CHECK(*m.value(ak::mem::robot_sonar, i) == doctest::Approx(i + 1));
            CHECK(m.written_at(ak::mem::robot_sonar, i) == 4.0);
        }
        const double three[3] = {0.5, std::nan(""), 0.7};
        CHECK(m.write(ak::mem::robot_sonar, three, 5.0) == borg::write_status::refused_nan);
        CHECK(*m.value(ak::mem::robot_sonar, 0) == doctest::Approx(0.5));
        CHECK(*m.value(ak::mem::robot_sonar, 1) == doctest::Approx(2.0));  // the NaN refused, the old value stays
        CHECK(m.written_at(ak::mem::robot_sonar, 1) == 4.0);
        CHECK(*m.value(ak::mem::robot_sonar, 2) == doctest::Approx(0.7));
        CHECK(m.written_at(ak::mem::robot_sonar, 3) == 4.0);  // beyond the values given: untouched
        const std::array<double, 9> too_many{};
        CHECK(m.write(ak::mem::robot_sonar, std::span<const double>{too_many}, 6.0) ==
              borg::write_status::refused_index_out_of_range);
        CHECK(m.written_at(ak::mem::robot_sonar, 7) == 6.0);  // the first eight are written
    }
    SUBCASE("bool, int and enumeration elements") {
        CHECK(m.write(ak::mem::door_open, 1, true, 0.0) == borg::write_status::ok);
        CHECK(m.write(ak::mem::bin_count, 3, 7, 0.0) == borg::write_status::ok);
        CHECK(m.write(ak::mem::bin_count, 0, UINT64_MAX, 0.0) == borg::write_status::refused_out_of_range);
        CHECK(m.write(ak::mem::seen_at, 1, ak::place::hall, 0.0) == borg::write_status::ok);
        CHECK(*m.value(ak::mem::door_open, 1) == true);
        CHECK_FALSE(m.value(ak::mem::door_open, 0).has_value());
        CHECK(*m.value(ak::mem::bin_count, 3) == 7);
        CHECK_FALSE(m.value(ak::mem::bin_count, 0).has_value());
        CHECK(*m.value(ak::mem::seen_at, 1) == ak::place::hall);
    }
}

TEST_CASE("m.isnow of an element: that element's freshness, not the array's") {
    memory_type m;
    m.write(ak::mem::robot_sonar, 2, 0.3, 0.0);
    m.set_now(0.4);
    CHECK(m.holds(near2));
    m.write(ak::mem::robot_sonar, 3, 0.3, 0.9);  // another disc read later
    m.set_now(0.9);
    CHECK_FALSE(m.holds(near2));  // element 2 is 0.9 s old, freshness 0.5
    CHECK(m.holds(ak::mem::robot_sonar[borg::index<2>] < 0.4));  // its value is still there
    CHECK(m.holds(borg::isnow(ak::mem::robot_sonar[borg::index<3>] < 0.4)));
    m.write(ak::mem::robot_sonar, 2, 0.5, 0.9);
    CHECK_FALSE(m.holds(near2));  // fresh, but not near
    m.write(ak::mem::robot_sonar, 2, 0.35, 0.9);
    CHECK(m.holds(near2));
}

TEST_CASE("an index from an int key: outside the array or stale, the term is never written") {
    memory_type m;
    const std::array<double, 8> near{0.1, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1};
    m.write(ak::mem::robot_sonar, near, 0.0);
    CHECK_FALSE(m.holds(near_which));  // which never written
    m.write(ak::mem::which, 4, 0.0);
    CHECK(m.holds(near_which));
    for (int outside : {8, 9, -1, 1000}) {
        CAPTURE(outside);
        m.write(ak::mem::which, outside, 0.0);
        CHECK_FALSE(m.holds(near_which));
        CHECK_FALSE(m.holds(ak::mem::robot_sonar[ak::mem::which] < 0.4));
        CHECK_FALSE(m.holds(ak::mem::robot_sonar[ak::mem::which] >= 0.4));  // neither: unknown
        CHECK(m.holds(!(ak::mem::robot_sonar[ak::mem::which] < 0.4)));
    }
    m.write(ak::mem::which, 7, 0.0);
    CHECK(m.holds(near_which));
    m.write(ak::mem::robot_sonar, 7, 0.1, 0.2);
    m.set_now(5.1);  // which (freshness 5) is stale, element 7 is stale too
    CHECK_FALSE(m.holds(near_which));
    m.write(ak::mem::robot_sonar, 7, 0.1, 5.1);
    CHECK_FALSE(m.holds(near_which));  // element 7 fresh, the index key stale
    m.write(ak::mem::which, 7, 5.1);
    CHECK(m.holds(near_which));
}

TEST_CASE("m.wasever of an element latches on a write to it between two checks") {
    borg::memory<ak::memory_schema, borg::type_list<std::remove_cvref_t<decltype(ever_near0)>>> m;
    REQUIRE(m.watch(ever_near0));
    CHECK_FALSE(m.holds(ever_near0));
    m.write(ak::mem::robot_sonar, 1, 0.05, 0.0);  // another element: no latch
    CHECK_FALSE(m.holds(ever_near0));
    m.write(ak::mem::robot_sonar, 0, 0.05, 0.1);
    m.write(ak::mem::robot_sonar, 0, 0.5, 0.2);
    CHECK(m.holds(ever_near0));
}

TEST_CASE("the executive: a parameter as the index, range-checked when evaluated") {
    using exec_type = borg::executive<ak::watch>;
    SUBCASE("self.side = 2: done once element 2 is near and fresh") {
        exec_type exec;
        exec.start({.side = 2});
        exec.tick(0.0);
        exec.memory().write(ak::mem::robot_sonar, 3, 0.1, 0.0);
        exec.tick(0.1);
        CHECK(exec.status() == borg::status::running);
        exec.memory().write(ak::mem::robot_sonar, 2, 0.1, 0.1);
        exec.tick(0.2);
        CHECK(exec.status() == borg::status::finished);
        CHECK_FALSE(exec.failed());
    }
    SUBCASE("self.side outside the array: never done, though every element is near") {
        for (std::int64_t side : {8, -1, 100}) {
            CAPTURE(side);
            exec_type exec;
            exec.start({.side = side});
            const std::array<double, 8> near{0.2, 0.2, 0.2, 0.2, 0.2, 0.2, 0.2, 0.2};
            exec.memory().write(ak::mem::robot_sonar, near, 0.0);
            exec.tick(0.0);
            exec.tick(0.1);
            CHECK(exec.status() == borg::status::running);
        }
    }
    SUBCASE("the exception: m.wasever(robot.sonar[0] < 0.1), true only between two ticks") {
        exec_type exec;
        exec.start({.side = 2});
        exec.tick(0.0);
        exec.memory().write(ak::mem::robot_sonar, 0, 0.05, 0.05);
        exec.memory().write(ak::mem::robot_sonar, 0, 0.9, 0.06);
        exec.tick(0.1);
        CHECK(exec.failed());
        REQUIRE(exec.reasons().size() == 1);
        CHECK(exec.reasons()[0].text == "m.wasever(robot.sonar[0] < 0.1)");
    }
}

TEST_CASE("the executive: an int key as the index, a literal index, an enumeration element") {
    borg::executive<ak::by_key> exec;
    exec.start();
    exec.tick(0.0);
    auto& m = exec.memory();
    m.write(ak::mem::door_open, 2, true, 0.0);
    m.write(ak::mem::bin_count, 3, 3, 0.0);
    m.write(ak::mem::seen_at, 1, ak::place::hall, 0.0);
    m.write(ak::mem::which, 1, 0.0);  // door 1: never written
    exec.tick(0.1);
    CHECK(exec.status() == borg::status::running);
    m.write(ak::mem::which, 3, 0.1);  // outside bool[3]
    exec.tick(0.2);
    CHECK(exec.status() == borg::status::running);
    m.write(ak::mem::which, 2, 0.2);
    exec.tick(0.3);
    CHECK(exec.status() == borg::status::finished);
}

TEST_CASE("the executive: a child's precondition indexed by the parent's parameter") {
    borg::executive<ak::parent> exec;
    exec.start({.disc = 6});
    exec.tick(0.0);
    auto& m = exec.memory();
    m.write(ak::mem::robot_sonar, 7, 1.5, 0.0);   // m.wasever(robot.sonar[7] > 1.0) latches
    m.write(ak::mem::robot_sonar, 5, 1.0, 0.0);   // not the parent's disc (6)
    exec.tick(0.1);
    CHECK(exec.find("parent/watch")->status == borg::status::idle);
    m.write(ak::mem::robot_sonar, 6, 1.0, 0.1);
    exec.tick(0.2);
    CHECK(exec.find("parent/watch")->status == borg::status::running);  // watch: self.side = 5
    m.write(ak::mem::robot_sonar, 5, 0.3, 0.2);
    exec.tick(0.3);
    exec.tick(0.4);
    CHECK(exec.status() == borg::status::finished);
}
