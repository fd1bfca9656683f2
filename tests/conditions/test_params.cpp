// Parameters of a behavior (`self.p`) of every type, and the parameter
// struct as an aggregate: designated initializers and Boost.PFR.
#include <cstdint>
#include <string_view>
#include <type_traits>

#include <boost/pfr.hpp>
#include <doctest/doctest.h>

#include "test_schema.hpp"

using namespace test;
using namespace borg::conditions;
namespace ex = borg::expr;

TEST_CASE("a parameter of each type has the value type of its member") {
    static_assert(std::is_same_v<vt<decltype(self::urgent)>, bool>);
    static_assert(std::is_same_v<vt<decltype(self::retries)>, std::int64_t>);
    static_assert(std::is_same_v<vt<decltype(self::speed)>, double>);
    static_assert(std::is_same_v<vt<decltype(self::object)>, std::string_view>);
    static_assert(std::is_same_v<vt<decltype(self::target)>, location>);
    static_assert(std::is_same_v<vt<decltype(self::attempts)>, std::int64_t>);  // an int member

    static_assert(decltype(self::target)::name == "target");
    static_assert(decltype(self::object)::name == "object");
    static_assert(std::is_same_v<decltype(self::speed)::params_type, params>);

    using p = decltype(self::retries);
    static_assert(borg::condition_node<p>);
    static_assert(!borg::reads_memory_v<p>);
    static_assert(!borg::reads_child_status_v<p>);
    static_assert(!borg::has_memory_query_v<p>);
    static_assert(std::is_same_v<borg::keys_read_t<p>, borg::type_list<>>);
    CHECK(true);
}

TEST_CASE("a parameter reads env.params()") {
    environment env;
    env.parameters = params{.urgent = true, .retries = 2, .speed = 0.5, .object = "mug",
                            .target = location::living_room, .attempts = 4};

    CHECK(eval(self::urgent, env).known);
    CHECK(eval(self::urgent, env).value);
    CHECK(eval(self::retries, env).value == 2);
    CHECK(eval(self::speed, env).value == 0.5);
    CHECK(eval(self::object, env).value == "mug");
    CHECK(eval(self::target, env).value == location::living_room);
    CHECK(eval(self::attempts, env).value == 4);

    CHECK(holds(self::urgent, env));
    CHECK(holds(self::urgent == true, env));
    CHECK(holds(self::retries < 3, env));
    CHECK(holds(self::retries * 2 == self::attempts, env));
    CHECK(holds(self::speed * self::retries == 1, env));
    CHECK(holds(self::object == "mug", env));
    CHECK(holds(self::object != std::string_view{"cup"}, env));
    CHECK(holds(self::target == location::living_room, env));
    CHECK(holds(!(self::target == location::kitchen), env));

    env.parameters.object = "cup";
    env.parameters.urgent = false;
    CHECK(holds(self::object == "cup", env));
    CHECK_FALSE(holds(self::urgent, env));
}

TEST_CASE("parameters compare with memory keys of the same type") {
    environment env;
    env.parameters = params{.retries = 3, .object = "cup", .target = location::hallway};
    env.write<keys::count>(3).write<keys::label>("cup").write<keys::place>(location::hallway);
    CHECK(holds(mem::count == self::retries, env));
    CHECK(holds(mem::label == self::object, env));
    CHECK(holds(self::target == mem::place, env));
    CHECK(holds(isnow(mem::label == self::object && mem::place == self::target), env));
    env.write<keys::label>("mug");
    CHECK_FALSE(holds(mem::label == self::object, env));
    // The parameter is always known: against a key never written, false.
    const environment empty;
    CHECK_FALSE(holds(mem::count == self::retries, empty));
    CHECK_FALSE(holds(mem::count != self::retries, empty));
}

TEST_CASE("the parameter struct takes designated initializers") {
    constexpr params p{.retries = 3, .object = "cup", .target = location::kitchen};
    static_assert(std::is_aggregate_v<params>);
    static_assert(!p.urgent);
    static_assert(p.retries == 3);
    static_assert(p.speed == 0.0);
    static_assert(p.object == "cup");
    static_assert(p.object.size() == 3);
    static_assert(p.target == location::kitchen);
    static_assert(p.attempts == 0);

    constexpr params defaults{};
    static_assert(defaults.object.size() == 0);
    static_assert(defaults.target == location::kitchen);  // the first member
    CHECK(p.object.view() == "cup");
}

TEST_CASE("Boost.PFR reflects the parameter struct") {
    static_assert(boost::pfr::tuple_size_v<params> == 6);
    static_assert(std::is_same_v<boost::pfr::tuple_element_t<0, params>, bool>);
    static_assert(std::is_same_v<boost::pfr::tuple_element_t<1, params>, std::int64_t>);
    static_assert(std::is_same_v<boost::pfr::tuple_element_t<2, params>, double>);
    static_assert(std::is_same_v<boost::pfr::tuple_element_t<3, params>, borg::string<16>>);
    static_assert(std::is_same_v<boost::pfr::tuple_element_t<4, params>, location>);
    static_assert(std::is_same_v<boost::pfr::tuple_element_t<5, params>, int>);

    params p{.urgent = true, .retries = 7, .speed = 1.5, .object = "bottle",
             .target = location::hallway, .attempts = 2};
    CHECK(boost::pfr::get<0>(p));
    CHECK(boost::pfr::get<1>(p) == 7);
    CHECK(boost::pfr::get<2>(p) == 1.5);
    CHECK(boost::pfr::get<3>(p).view() == "bottle");
    CHECK(boost::pfr::get<4>(p) == location::hallway);
    CHECK(boost::pfr::get<5>(p) == 2);

    // Writing through PFR is seen by the condition.
    environment env;
    boost::pfr::get<3>(env.parameters) = "cup";
    boost::pfr::get<4>(env.parameters) = location::living_room;
    CHECK(holds(self::object == "cup" && self::target == location::living_room, env));

    // Every field is a condition value type.
    int fields = 0;
    boost::pfr::for_each_field(p, [&](const auto& field) {
        static_assert(ex::condition_value_type<std::remove_cvref_t<decltype(field)>>);
        ++fields;
    });
    CHECK(fields == 6);

    const params q = p;
    CHECK(boost::pfr::eq(p, q));
    params r = p;
    r.object = "cup";
    CHECK(boost::pfr::ne(p, r));
}
