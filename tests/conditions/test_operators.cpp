// Every operator of the condition DSL: its value type, its result, how
// integers and floats mix, the literal forms and precedence as C++ builds it.
#include <cstdint>
#include <limits>
#include <string>
#include <string_view>
#include <type_traits>

#include <doctest/doctest.h>

#include "test_schema.hpp"

using namespace test;
using namespace borg::conditions;
namespace ex = borg::expr;
using i64 = std::int64_t;

namespace {

environment written() {
    environment env;
    env.write<keys::holding>(true)
        .write<keys::count>(3)
        .write<keys::battery>(11.5)
        .write<keys::label>("cup")
        .write<keys::place>(location::kitchen)
        .write<keys::visible>(false)
        .write<keys::joints>(6);
    return env;
}

}  // namespace

// ---------------------------------------------------------------- value types

TEST_CASE("value types of the C++ types a condition can hold") {
    static_assert(std::is_same_v<ex::condition_value_t<bool>, bool>);
    static_assert(std::is_same_v<ex::condition_value_t<int>, i64>);
    static_assert(std::is_same_v<ex::condition_value_t<std::uint8_t>, i64>);
    static_assert(std::is_same_v<ex::condition_value_t<std::int64_t>, i64>);
    static_assert(std::is_same_v<ex::condition_value_t<float>, double>);
    static_assert(std::is_same_v<ex::condition_value_t<double>, double>);
    static_assert(std::is_same_v<ex::condition_value_t<borg::string<8>>, std::string_view>);
    static_assert(std::is_same_v<ex::condition_value_t<std::string_view>, std::string_view>);
    static_assert(std::is_same_v<ex::condition_value_t<const char*>, std::string_view>);
    static_assert(std::is_same_v<ex::condition_value_t<location>, location>);
    static_assert(std::is_same_v<ex::condition_value_t<const bool&>, bool>);
    static_assert(!ex::condition_value_type<char>);
    static_assert(!ex::condition_value_type<void*>);

    static_assert(std::is_same_v<vt<decltype(mem::holding)>, bool>);
    static_assert(std::is_same_v<vt<decltype(mem::count)>, i64>);
    static_assert(std::is_same_v<vt<decltype(mem::joints)>, i64>);  // declared as int
    static_assert(std::is_same_v<vt<decltype(mem::battery)>, double>);
    static_assert(std::is_same_v<vt<decltype(mem::label)>, std::string_view>);
    static_assert(std::is_same_v<vt<decltype(mem::place)>, location>);
    CHECK(true);
}

TEST_CASE("comparisons are bool, arithmetic is int if both sides are int, else float") {
    static_assert(std::is_same_v<vt<decltype(mem::count == 1)>, bool>);
    static_assert(std::is_same_v<vt<decltype(mem::count != 1)>, bool>);
    static_assert(std::is_same_v<vt<decltype(mem::count < 1.5)>, bool>);
    static_assert(std::is_same_v<vt<decltype(mem::battery <= mem::count)>, bool>);
    static_assert(std::is_same_v<vt<decltype(mem::battery > 1)>, bool>);
    static_assert(std::is_same_v<vt<decltype(mem::battery >= 1.0)>, bool>);
    static_assert(std::is_same_v<vt<decltype(mem::label == "cup")>, bool>);
    static_assert(std::is_same_v<vt<decltype(mem::place == location::kitchen)>, bool>);
    static_assert(std::is_same_v<vt<decltype(mem::holding == mem::visible)>, bool>);

    static_assert(std::is_same_v<vt<decltype(mem::count + 1)>, i64>);
    static_assert(std::is_same_v<vt<decltype(mem::count - mem::joints)>, i64>);
    static_assert(std::is_same_v<vt<decltype(mem::count * 2)>, i64>);
    static_assert(std::is_same_v<vt<decltype(mem::count / 2)>, i64>);
    static_assert(std::is_same_v<vt<decltype(mem::count + 1.0)>, double>);
    static_assert(std::is_same_v<vt<decltype(2.0 - mem::count)>, double>);
    static_assert(std::is_same_v<vt<decltype(mem::battery * mem::count)>, double>);
    static_assert(std::is_same_v<vt<decltype(mem::count / mem::battery)>, double>);
    static_assert(std::is_same_v<vt<decltype(mem::battery / 2)>, double>);

    static_assert(std::is_same_v<vt<decltype(-mem::count)>, i64>);
    static_assert(std::is_same_v<vt<decltype(-mem::battery)>, double>);
    static_assert(std::is_same_v<vt<decltype(!mem::holding)>, bool>);
    static_assert(std::is_same_v<vt<decltype(mem::holding && mem::visible)>, bool>);
    static_assert(std::is_same_v<vt<decltype(mem::holding || true)>, bool>);
    CHECK(true);
}

TEST_CASE("the type rules, as the operators' constraints see them") {
    // == and != : number with number, or two values of one type.
    static_assert(ex::equality_comparable_v<i64, double>);
    static_assert(ex::equality_comparable_v<double, i64>);
    static_assert(ex::equality_comparable_v<bool, bool>);
    static_assert(ex::equality_comparable_v<std::string_view, std::string_view>);
    static_assert(ex::equality_comparable_v<location, location>);
    static_assert(!ex::equality_comparable_v<bool, i64>);
    static_assert(!ex::equality_comparable_v<bool, std::string_view>);
    static_assert(!ex::equality_comparable_v<location, i64>);
    static_assert(!ex::equality_comparable_v<location, undeclared_colour>);
    static_assert(std::is_same_v<ex::arithmetic_result_t<i64, i64>, i64>);
    static_assert(std::is_same_v<ex::arithmetic_result_t<i64, double>, double>);
    static_assert(std::is_same_v<ex::arithmetic_result_t<double, i64>, double>);
    static_assert(std::is_same_v<ex::arithmetic_result_t<double, double>, double>);
    CHECK(true);
}

// ---------------------------------------------------------------- results

TEST_CASE("== and != on every value type") {
    const auto env = written();
    CHECK(holds(mem::holding == true, env));
    CHECK_FALSE(holds(mem::holding == false, env));
    CHECK(holds(mem::holding != false, env));
    CHECK(holds(mem::holding != mem::visible, env));
    CHECK_FALSE(holds(mem::holding == mem::visible, env));

    CHECK(holds(mem::count == 3, env));
    CHECK(holds(mem::count != 4, env));
    CHECK_FALSE(holds(mem::count != 3, env));
    CHECK(holds(mem::count == mem::joints - 3, env));

    CHECK(holds(mem::battery == 11.5, env));
    CHECK(holds(mem::battery != 11.0, env));

    CHECK(holds(mem::label == "cup", env));
    CHECK_FALSE(holds(mem::label == "cups", env));
    CHECK(holds(mem::label != "mug", env));
    CHECK(holds("cup" == mem::label, env));

    CHECK(holds(mem::place == location::kitchen, env));
    CHECK(holds(mem::place != location::hallway, env));
    CHECK(holds(location::kitchen == mem::place, env));
}

TEST_CASE("< <= > >= on numbers") {
    const auto env = written();  // count 3, battery 11.5
    CHECK(holds(mem::count < 4, env));
    CHECK_FALSE(holds(mem::count < 3, env));
    CHECK(holds(mem::count <= 3, env));
    CHECK_FALSE(holds(mem::count <= 2, env));
    CHECK(holds(mem::count > 2, env));
    CHECK_FALSE(holds(mem::count > 3, env));
    CHECK(holds(mem::count >= 3, env));
    CHECK_FALSE(holds(mem::count >= 4, env));
    CHECK(holds(2 < mem::count, env));
    CHECK(holds(mem::battery > 11, env));
    CHECK(holds(mem::battery < 12, env));
    CHECK(holds(mem::battery >= 11.5, env));
    CHECK_FALSE(holds(mem::battery > 11.5, env));
    CHECK(holds(mem::count < mem::battery, env));
    CHECK(holds(mem::battery >= mem::count, env));
}

TEST_CASE("and, or, not") {
    environment env;
    for (bool a : {false, true}) {
        for (bool b : {false, true}) {
            env.write<keys::holding>(a).write<keys::visible>(b);
            CAPTURE(a);
            CAPTURE(b);
            CHECK(holds(mem::holding && mem::visible, env) == (a && b));
            CHECK(holds(mem::holding || mem::visible, env) == (a || b));
            CHECK(holds(!mem::holding, env) == !a);
            CHECK(holds(mem::holding && true, env) == a);
            CHECK(holds(false || mem::visible, env) == b);
            CHECK(holds(!(mem::holding == mem::visible), env) == (a != b));
        }
    }
}

TEST_CASE("arithmetic on integers and floats") {
    const auto env = written();  // count 3, battery 11.5, joints 6
    CHECK(eval(mem::count + 4, env).value == 7);
    CHECK(eval(mem::count - 5, env).value == -2);
    CHECK(eval(mem::count * mem::joints, env).value == 18);
    CHECK(eval(mem::joints / mem::count, env).value == 2);
    CHECK(eval(lit(7) / 2, env).value == 3);    // integer division
    CHECK(eval(lit(-7) / 2, env).value == -3);  // toward zero, as C++ divides
    CHECK(eval(lit(7.0) / 2, env).value == 3.5);
    CHECK(eval(lit(7) / 2.0, env).value == 3.5);
    CHECK(eval(mem::battery + mem::count, env).value == 14.5);
    CHECK(eval(mem::battery - 1, env).value == 10.5);
    CHECK(eval(mem::battery * 2, env).value == 23.0);
    CHECK(eval(mem::battery / 2, env).value == 5.75);
    CHECK(eval(-mem::count, env).value == -3);
    CHECK(eval(-mem::battery, env).value == -11.5);
    CHECK(eval(-(-mem::count), env).value == 3);
    CHECK(eval(mem::count + 4, env).known);
    CHECK(holds(mem::count * 2 == mem::joints, env));
    CHECK(holds(mem::battery / mem::count > 3.8, env));
}

TEST_CASE("integers and floats compare by value, exactly") {
    environment env;
    env.write<keys::count>(3).write<keys::battery>(3.0);
    CHECK(holds(mem::count == mem::battery, env));
    CHECK(holds(mem::battery == mem::count, env));
    CHECK(holds(mem::count == 3.0, env));
    CHECK_FALSE(holds(mem::count != 3.0, env));
    CHECK(holds(mem::count < 3.5, env));
    CHECK(holds(mem::count > 2.5, env));
    CHECK(holds(mem::count <= 3.0, env));
    CHECK(holds(3.0 >= mem::count, env));
    CHECK(holds(mem::battery == 3, env));
    CHECK(holds(mem::battery < 4, env));
    CHECK(holds(-3.5 < -mem::count, env));
    CHECK(holds(-2.5 > -mem::count, env));

    // Beyond 2^53 a double no longer holds every integer: the comparison is
    // still exact, not done on the integer rounded to double.
    constexpr i64 two_53 = i64{1} << 53;
    env.write<keys::count>(two_53 + 1).write<keys::battery>(static_cast<double>(two_53));
    CHECK(holds(mem::count > mem::battery, env));
    CHECK(holds(mem::count != mem::battery, env));
    CHECK_FALSE(holds(mem::count == mem::battery, env));
    CHECK(holds(mem::battery < mem::count, env));
    CHECK(holds(mem::count - 1 == mem::battery, env));

    constexpr i64 max = std::numeric_limits<i64>::max();
    constexpr i64 min = std::numeric_limits<i64>::min();
    env.write<keys::count>(max).write<keys::battery>(9223372036854775808.0);  // 2^63
    CHECK(holds(mem::count < mem::battery, env));
    CHECK_FALSE(holds(mem::count == mem::battery, env));
    env.write<keys::count>(min).write<keys::battery>(-9223372036854775808.0);  // -2^63
    CHECK(holds(mem::count == mem::battery, env));
    env.write<keys::battery>(-1e300);
    CHECK(holds(mem::count > mem::battery, env));
    env.write<keys::battery>(std::numeric_limits<double>::infinity());
    CHECK(holds(mem::count < mem::battery, env));

    // NaN is a known value that equals nothing.
    env.write<keys::count>(0).write<keys::battery>(std::numeric_limits<double>::quiet_NaN());
    CHECK_FALSE(holds(mem::count == mem::battery, env));
    CHECK(holds(mem::count != mem::battery, env));
    CHECK_FALSE(holds(mem::count < mem::battery, env));
    CHECK_FALSE(holds(mem::battery >= mem::count, env));
}

// ---------------------------------------------------------------- literals

TEST_CASE("literal forms") {
    static_assert(std::is_same_v<decltype(lit(true)), ex::literal<bool>>);
    static_assert(std::is_same_v<decltype(lit(5)), ex::literal<i64>>);
    static_assert(std::is_same_v<decltype(lit(5u)), ex::literal<i64>>);
    static_assert(std::is_same_v<decltype(lit(2.5)), ex::literal<double>>);
    static_assert(std::is_same_v<decltype(lit(2.5f)), ex::literal<double>>);
    static_assert(std::is_same_v<decltype(lit("cup")), ex::literal<std::string_view>>);
    static_assert(std::is_same_v<decltype(lit(std::string_view{"cup"})), ex::literal<std::string_view>>);
    static_assert(std::is_same_v<decltype(lit(location::hallway)), ex::literal<location>>);

    static_assert(lit(true).value);
    static_assert(lit(5).value == 5);
    static_assert(lit(2.5).value == 2.5);
    static_assert(lit("cup").value == "cup");
    static_assert(lit("cup").value.size() == 3);
    static_assert(lit(location::hallway).value == location::hallway);

    // A bare C++ value beside a node becomes a literal, on either side.
    static_assert(std::is_same_v<decltype(mem::count == 5),
                                 ex::binary<ex::op_equal, ex::memory_key<keys::count>, ex::literal<i64>>>);
    static_assert(std::is_same_v<decltype(5 == mem::count),
                                 ex::binary<ex::op_equal, ex::literal<i64>, ex::memory_key<keys::count>>>);
    static_assert(std::is_same_v<decltype(mem::label == std::string_view{"cup"}),
                                 ex::binary<ex::op_equal, ex::memory_key<keys::label>, ex::literal<std::string_view>>>);
    static_assert(std::is_same_v<decltype(mem::place != location::kitchen),
                                 ex::binary<ex::op_not_equal, ex::memory_key<keys::place>, ex::literal<location>>>);

    const auto env = written();
    CHECK(holds(lit(true), env));
    CHECK_FALSE(holds(lit(false), env));
    CHECK(holds(lit(5) == 5, env));
    CHECK(holds(lit(2.5) > 2, env));
    CHECK(holds(lit("cup") == mem::label, env));
    CHECK(holds(mem::label == std::string_view{"cup"}, env));
    const std::string owned = "cup";
    CHECK(holds(mem::label == std::string_view{owned}, env));
    const char* pointer = "cup";
    CHECK(holds(mem::label == pointer, env));
    CHECK(holds(lit(location::kitchen) == mem::place, env));
    CHECK(eval(lit(5), env).known);

    // What may not be a literal: a string that owns its text (the literal
    // would outlive it) and a char.
    static_assert(ex::literal_operand<std::string_view>);
    static_assert(ex::literal_operand<const char*>);
    static_assert(ex::literal_operand<char[4]>);
    static_assert(!ex::literal_operand<std::string>);
    static_assert(!ex::literal_operand<borg::string<8>>);
    static_assert(!ex::literal_operand<char>);
    static_assert(!ex::literal_operand<decltype(mem::count)>);
}

// ---------------------------------------------------------------- precedence

// The cases below are written without the parentheses the compiler
// suggests, on purpose: they show what C++ builds from them.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wparentheses"
#pragma GCC diagnostic ignored "-Wlogical-not-parentheses"

TEST_CASE("precedence and grouping are C++'s") {
    using K = ex::memory_key<keys::count>;
    using B = ex::memory_key<keys::holding>;
    using V = ex::memory_key<keys::visible>;
    using L = ex::literal<i64>;

    // * before +, left to right within a level.
    static_assert(std::is_same_v<decltype(mem::count + mem::count * 2),
                                 ex::binary<ex::op_plus, K, ex::binary<ex::op_times, K, L>>>);
    static_assert(std::is_same_v<decltype((mem::count + mem::count) * 2),
                                 ex::binary<ex::op_times, ex::binary<ex::op_plus, K, K>, L>>);
    static_assert(std::is_same_v<decltype(mem::count - 1 - 2),
                                 ex::binary<ex::op_minus, ex::binary<ex::op_minus, K, L>, L>>);
    static_assert(std::is_same_v<decltype(mem::count / 2 * 3),
                                 ex::binary<ex::op_times, ex::binary<ex::op_divide, K, L>, L>>);
    // unary - binds tightest.
    static_assert(std::is_same_v<decltype(-mem::count * 2),
                                 ex::binary<ex::op_times, ex::unary<ex::op_negate, K>, L>>);
    // arithmetic before comparison, comparison before and, and before or.
    static_assert(std::is_same_v<decltype(mem::count + 1 < 5),
                                 ex::binary<ex::op_less, ex::binary<ex::op_plus, K, L>, L>>);
    static_assert(std::is_same_v<decltype(mem::count > 1 && mem::holding),
                                 ex::binary<ex::op_and, ex::binary<ex::op_greater, K, L>, B>>);
    static_assert(std::is_same_v<decltype(mem::holding || mem::visible && mem::holding),
                                 ex::binary<ex::op_or, B, ex::binary<ex::op_and, V, B>>>);
    static_assert(std::is_same_v<decltype((mem::holding || mem::visible) && mem::holding),
                                 ex::binary<ex::op_and, ex::binary<ex::op_or, B, V>, B>>);
    // In C++ `!` binds tighter than `==`, unlike `not` in behaviors.config:
    // `!a == b` is `(!a) == b`; write `!(a == b)` for `not a == b`.
    static_assert(std::is_same_v<decltype(!mem::holding == mem::visible),
                                 ex::binary<ex::op_equal, ex::unary<ex::op_not, B>, V>>);
    static_assert(std::is_same_v<decltype(!(mem::holding == mem::visible)),
                                 ex::unary<ex::op_not, ex::binary<ex::op_equal, B, V>>>);

    const auto env = written();  // count 3, holding true, visible false
    CHECK(eval(mem::count + mem::count * 2, env).value == 9);
    CHECK(eval((mem::count + mem::count) * 2, env).value == 12);
    CHECK(eval(mem::count - 1 - 2, env).value == 0);
    CHECK(eval(lit(12) / 2 * 3, env).value == 18);
    CHECK(eval(-mem::count * 2, env).value == -6);
    CHECK(holds(mem::holding || mem::visible && false, env));
    CHECK_FALSE(holds((mem::holding || mem::visible) && false, env));
    CHECK(holds(!mem::holding == mem::visible, env));           // (!true) == false
    CHECK_FALSE(holds(!(mem::holding == mem::holding), env));
}

#pragma GCC diagnostic pop

TEST_CASE("operators are found for borg's nodes only") {
    // Plain C++ values keep their meaning: no node, no borg operator.
    static_assert(std::is_same_v<decltype(1 + 2), int>);
    static_assert(std::is_same_v<decltype(std::string_view{"a"} == "a"), bool>);
    static_assert(!ex::operand_pair<int, int>);
    static_assert(ex::operand_pair<int, decltype(mem::count)>);
    static_assert(ex::operand_pair<decltype(mem::count), double>);
    CHECK(true);
}
