// Unknown values: a memory key never written, an integer overflow, a
// division by zero. A comparison with an unknown is false (`!=` too); an
// unknown bool counts as false in and, or, not; arithmetic on an unknown is
// unknown. Nothing here is undefined behaviour (the sanitizer build checks).
#include <cstdint>
#include <limits>

#include <doctest/doctest.h>

#include "test_schema.hpp"

using namespace test;
using namespace borg::conditions;
using i64 = std::int64_t;

namespace {
constexpr i64 max = std::numeric_limits<i64>::max();
constexpr i64 min = std::numeric_limits<i64>::min();
}  // namespace

TEST_CASE("a key never written is unknown") {
    const environment env;  // nothing written
    CHECK_FALSE(eval(mem::holding, env).known);
    CHECK_FALSE(eval(mem::count, env).known);
    CHECK_FALSE(eval(mem::label, env).known);
    CHECK_FALSE(holds(mem::holding, env));
}

TEST_CASE("every comparison with an unknown is false, != included") {
    const environment env;
    CHECK_FALSE(holds(mem::holding == true, env));
    CHECK_FALSE(holds(mem::holding == false, env));
    CHECK_FALSE(holds(mem::holding != true, env));
    CHECK_FALSE(holds(mem::holding != false, env));
    CHECK_FALSE(holds(mem::count == 0, env));
    CHECK_FALSE(holds(mem::count != 0, env));
    CHECK_FALSE(holds(mem::count < 0, env));
    CHECK_FALSE(holds(mem::count <= 0, env));
    CHECK_FALSE(holds(mem::count > 0, env));
    CHECK_FALSE(holds(mem::count >= 0, env));
    CHECK_FALSE(holds(mem::battery == 0.0, env));
    CHECK_FALSE(holds(mem::battery != 0.0, env));
    CHECK_FALSE(holds(mem::battery < 1e308, env));
    CHECK_FALSE(holds(mem::label == "", env));
    CHECK_FALSE(holds(mem::label != "cup", env));
    CHECK_FALSE(holds(mem::place == location::kitchen, env));
    CHECK_FALSE(holds(mem::place != location::kitchen, env));
    // Two unknowns are not equal either, nor is an unknown equal to itself.
    CHECK_FALSE(holds(mem::count == mem::count, env));
    CHECK_FALSE(holds(mem::count != mem::joints, env));
    // The comparison itself is known (false), so it can be combined.
    CHECK(eval(mem::count == 0, env).known);
}

TEST_CASE("an unknown next to a known value still makes the comparison false") {
    environment env;
    env.write<keys::count>(1);
    CHECK_FALSE(holds(mem::count == mem::joints, env));
    CHECK_FALSE(holds(mem::count != mem::joints, env));
    CHECK_FALSE(holds(mem::joints < mem::count, env));
    CHECK_FALSE(holds(mem::count >= mem::battery, env));
}

TEST_CASE("an unknown bool counts as false in and, or, not") {
    environment env;
    env.write<keys::visible>(true);
    CHECK_FALSE(holds(mem::holding && mem::visible, env));
    CHECK_FALSE(holds(mem::visible && mem::holding, env));
    CHECK(holds(mem::holding || mem::visible, env));
    CHECK_FALSE(holds(mem::holding || false, env));
    CHECK(holds(!mem::holding, env));  // not (unknown) = not false
    CHECK(eval(!mem::holding, env).known);
    CHECK(eval(mem::holding && true, env).known);
    // A comparison with an unknown is false, so its negation is true.
    CHECK(holds(!(mem::count == 1), env));
    CHECK(holds(!(mem::count != 1), env));
}

TEST_CASE("arithmetic on an unknown is unknown") {
    const environment env;
    CHECK_FALSE(eval(mem::count + 1, env).known);
    CHECK_FALSE(eval(1 - mem::count, env).known);
    CHECK_FALSE(eval(mem::count * 0, env).known);
    CHECK_FALSE(eval(mem::battery / 1.0, env).known);
    CHECK_FALSE(eval(mem::count + 1.5, env).known);
    CHECK_FALSE(eval(-mem::count, env).known);
    CHECK_FALSE(eval(-mem::battery, env).known);
    CHECK_FALSE(holds(mem::count * 0 == 0, env));
    CHECK_FALSE(holds(mem::count * 0 != 0, env));
}

TEST_CASE("integer overflow is unknown") {
    environment env;
    env.write<keys::count>(max);
    CHECK_FALSE(eval(mem::count + 1, env).known);
    CHECK_FALSE(eval(1 + mem::count, env).known);
    CHECK_FALSE(eval(mem::count * 2, env).known);
    CHECK_FALSE(eval(mem::count - -1, env).known);
    CHECK_FALSE(eval(-mem::count - 2, env).known);
    CHECK_FALSE(holds(mem::count + 1 > 0, env));
    CHECK_FALSE(holds(mem::count + 1 < 0, env));
    CHECK_FALSE(holds(mem::count + 1 != 0, env));
    // At the edge, without overflow, the value is known.
    CHECK(eval(mem::count + 0, env).value == max);
    CHECK(eval(mem::count * 1, env).value == max);
    CHECK(eval(-mem::count - 1, env).value == min);
    CHECK(eval(-mem::count, env).value == -max);

    env.write<keys::count>(min);
    CHECK_FALSE(eval(mem::count - 1, env).known);
    CHECK_FALSE(eval(mem::count + -1, env).known);
    CHECK_FALSE(eval(mem::count * -1, env).known);
    CHECK_FALSE(eval(mem::count / -1, env).known);
    CHECK_FALSE(eval(-mem::count, env).known);
    CHECK_FALSE(eval(mem::count * mem::count, env).known);
    CHECK(eval(mem::count / 1, env).value == min);
    CHECK(eval(mem::count + max, env).value == -1);

    // Mixed with a float the arithmetic is float, which does not overflow
    // into unknown (it rounds, or becomes infinite).
    env.write<keys::count>(max);
    CHECK(eval(mem::count + 1.0, env).known);
    env.write<keys::battery>(1e308);
    CHECK(eval(mem::battery * 10, env).known);
    CHECK(holds(mem::battery * 10 > 1e308, env));
}

TEST_CASE("an unknown in the middle of an expression makes the whole value unknown") {
    environment env;
    env.write<keys::count>(max).write<keys::joints>(2);
    CHECK_FALSE(eval((mem::count + 1) - 5, env).known);
    CHECK_FALSE(eval((mem::count + 1) * 0, env).known);
    CHECK_FALSE(eval(mem::joints + (mem::count * mem::joints), env).known);
    CHECK_FALSE(holds(mem::count * mem::joints == mem::count * mem::joints, env));
    CHECK(holds(!(mem::count * mem::joints > 0), env));
    CHECK(holds(mem::count * mem::joints > 0 || mem::joints == 2, env));
}

TEST_CASE("division by zero is unknown") {
    environment env;
    env.write<keys::count>(7).write<keys::joints>(0).write<keys::battery>(0.0);
    CHECK_FALSE(eval(mem::count / 0, env).known);
    CHECK_FALSE(eval(mem::count / mem::joints, env).known);
    CHECK_FALSE(eval(lit(0) / 0, env).known);
    CHECK_FALSE(eval(mem::count / 0.0, env).known);
    CHECK_FALSE(eval(mem::count / -0.0, env).known);
    CHECK_FALSE(eval(mem::count / mem::battery, env).known);
    CHECK_FALSE(eval(1.5 / mem::joints, env).known);
    CHECK_FALSE(eval(mem::battery / mem::battery, env).known);  // 0.0 / 0.0
    CHECK_FALSE(holds(mem::count / 0 == 0, env));
    CHECK_FALSE(holds(mem::count / 0 != 0, env));
    CHECK_FALSE(holds(mem::count / 0.0 > 0, env));
    // Division of zero, or by something else, is fine.
    CHECK(eval(mem::joints / mem::count, env).value == 0);
    CHECK(eval(mem::battery / 2, env).value == 0.0);
}

TEST_CASE("truth (whether a condition holds, as plain bools) agrees with eval, unknowns and staleness included") {
    // Each of two bool keys never written, false or true, fresh or stale.
    struct key_state {
        bool written, value, fresh;
    };
    const key_state states[] = {{false, false, false}, {true, false, true}, {true, true, true},
                                {true, false, false},  {true, true, false}};
    int checked = 0;
    for (const key_state a : states) {
        for (const key_state b : states) {
            environment env;
            if (a.written) env.write<keys::holding>(a.value);
            if (!a.fresh) env.make_stale<keys::holding>();
            if (b.written) env.write<keys::visible>(b.value);
            if (!b.fresh) env.make_stale<keys::visible>();
            const auto agrees = [&](const auto& c) {
                const auto v = c.eval(env);
                ++checked;
                return borg::expr::truth(c, env) == (v.known && v.value);
            };
            INFO("holding " << a.written << a.value << a.fresh << ", visible " << b.written << b.value << b.fresh);
            CHECK(agrees(mem::holding && mem::visible));
            CHECK(agrees(mem::holding || mem::visible));
            CHECK(agrees(!mem::holding));
            CHECK(agrees(!(mem::holding && mem::visible)));
            CHECK(agrees(!(mem::holding == true) || mem::visible == false));
            CHECK(agrees(isnow(mem::holding && mem::visible)));
            CHECK(agrees(isnow(mem::holding) || mem::visible));
            CHECK(agrees(!isnow(mem::holding || mem::visible)));
            CHECK(agrees(isnow(!mem::holding && mem::visible)));
            CHECK(agrees(isnow(mem::holding != mem::visible) && !isnow(mem::visible)));
        }
    }
    CHECK(checked == 250);
}
