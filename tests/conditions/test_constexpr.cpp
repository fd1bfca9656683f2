// Conditions are literal types and evaluate in constant expressions, with
// an environment that is itself constexpr.
#include <cstdint>
#include <limits>

#include <doctest/doctest.h>

#include "test_schema.hpp"

using namespace test;
using namespace borg::conditions;

namespace {

constexpr environment make_env() {
    environment env;
    env.write<keys::holding>(true)
        .write<keys::count>(std::numeric_limits<std::int64_t>::max())
        .write<keys::battery>(11.5)
        .write<keys::label>("cup")
        .write<keys::place>(location::hallway)
        .write<keys::visible>(false);  // joints never written
    env.make_stale<keys::visible>();
    env.parameters = params{.urgent = true, .retries = 2, .speed = 0.25, .object = "cup",
                            .target = location::hallway, .attempts = 1};
    env.with_child(0, "grab", {.finished = true}).with_child(1, "walk", {.running = true});
    env.latch = true;
    return env;
}

constexpr environment env = make_env();

// Conditions are constexpr values.
constexpr auto postcondition = isnow(mem::place == self::target) && child<"grab">.finished();
constexpr borg::named_condition named{"m.isnow(robot.place == self.target) and grab.finished()", postcondition};

}  // namespace

// Every static_assert is evaluated while compiling; the test case exists
// so the file reports something when run.
static_assert(holds(mem::holding, env));
static_assert(holds(mem::holding == true, env));
static_assert(holds(mem::battery > 11 && mem::battery < 12.0, env));
static_assert(holds(mem::label == "cup", env));
static_assert(holds(mem::place == location::hallway, env));
static_assert(holds(!mem::visible, env));
static_assert(eval(mem::battery * 2, env).value == 23.0);
static_assert(eval(lit(7) / 2, env).value == 3);
static_assert(eval(-mem::battery, env).value == -11.5);

// Unknowns in constant evaluation: overflow, division by zero, never written.
static_assert(!eval(mem::count + 1, env).known);
static_assert(!eval(mem::count * 2, env).known);
static_assert(!eval(-mem::count - 2, env).known);
static_assert(!eval(lit(1) / 0, env).known);
static_assert(!eval(mem::battery / 0.0, env).known);
static_assert(!eval(mem::joints, env).known);
static_assert(!holds(mem::joints == 0, env));
static_assert(!holds(mem::joints != 0, env));
static_assert(eval(mem::count - 1, env).value == std::numeric_limits<std::int64_t>::max() - 1);

// Mixed int/float comparison, exactly.
static_assert(holds(lit((std::int64_t{1} << 53) + 1) > static_cast<double>(std::int64_t{1} << 53), env));
static_assert(holds(lit(3) == 3.0, env));
static_assert(holds(2.5 < lit(3), env));

// Memory queries, children, parameters.
static_assert(holds(isnow(mem::holding), env));
static_assert(!holds(isnow(mem::visible == false), env));  // stale
static_assert(!holds(isnow(mem::holding && mem::visible == false), env));
static_assert(holds(wasever(mem::visible), env));  // the latch
static_assert(holds(child<"grab">.finished(), env));
static_assert(holds(child<"walk">.is_running(), env));
static_assert(!holds(child<"walk">.failed(), env));
static_assert(!holds(child<"other">.finished(), env));
static_assert(holds(self::urgent && self::retries == 2 && self::speed < 0.5, env));
static_assert(holds(self::object == mem::label, env));
static_assert(holds(self::attempts < self::retries, env));
static_assert(holds(postcondition, env));
static_assert(named.holds(env));
static_assert(named.text.starts_with("m.isnow"));

// An environment built in the constant expression itself.
static_assert([] {
    environment e;
    e.write<keys::count>(4);
    const bool before = holds(isnow(mem::count == 4), e);
    e.make_stale<keys::count>();
    return before && !holds(isnow(mem::count == 4), e) && holds(mem::count == 4, e);
}());

TEST_CASE("conditions evaluate in constant expressions") {
    CHECK(named.holds(env));
    CHECK(holds(postcondition, make_env()));
}
