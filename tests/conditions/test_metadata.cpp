// What a condition says of itself: the keys it reads, whether it reads
// memory, a child's status or contains a memory query; and named_condition.
#include <cstdint>
#include <limits>
#include <string_view>
#include <type_traits>

#include <doctest/doctest.h>

#include "test_schema.hpp"

#include <borg/detail/type_list_operations.hpp>

using namespace test;
using namespace borg::conditions;
namespace ex = borg::expr;

TEST_CASE("type_list operations") {
    using borg::type_list;
    static_assert(type_list<>::size == 0);
    static_assert(type_list<int, double>::size == 2);
    static_assert(borg::detail::list_contains_v<type_list<int, double>, double>);
    static_assert(!borg::detail::list_contains_v<type_list<int, double>, char>);
    static_assert(!borg::detail::list_contains_v<type_list<>, int>);
    static_assert(std::is_same_v<borg::detail::list_union_t<>, type_list<>>);
    static_assert(std::is_same_v<borg::detail::list_union_t<type_list<int, int, char>>, type_list<int, char>>);
    static_assert(std::is_same_v<borg::detail::list_union_t<type_list<int, char>, type_list<double, int>, type_list<>,
                                                    type_list<char, long>>,
                                 type_list<int, char, double, long>>);
    CHECK(true);
}

TEST_CASE("keys_read_t: each key once, in the order first read") {
    using borg::keys_read_t;
    using borg::type_list;
    static_assert(std::is_same_v<keys_read_t<decltype(mem::count)>, type_list<keys::count>>);
    static_assert(std::is_same_v<keys_read_t<decltype(lit(1))>, type_list<>>);
    static_assert(std::is_same_v<keys_read_t<decltype(self::retries)>, type_list<>>);
    static_assert(std::is_same_v<keys_read_t<decltype(child<"grab">.running())>, type_list<>>);
    static_assert(std::is_same_v<keys_read_t<decltype(lit(1) == self::retries)>, type_list<>>);

    static_assert(std::is_same_v<keys_read_t<decltype(mem::count == mem::count)>, type_list<keys::count>>);
    static_assert(std::is_same_v<keys_read_t<decltype(mem::holding || mem::count > 1)>,
                                 type_list<keys::holding, keys::count>>);
    static_assert(std::is_same_v<keys_read_t<decltype(mem::count > 1 || mem::holding)>,
                                 type_list<keys::count, keys::holding>>);
    static_assert(std::is_same_v<
                  keys_read_t<decltype((mem::count > 1 && mem::holding) || (mem::count < 5 && mem::visible) ||
                                       mem::holding)>,
                  type_list<keys::count, keys::holding, keys::visible>>);
    static_assert(std::is_same_v<
                  keys_read_t<decltype(mem::battery * mem::count + mem::joints - mem::count / mem::battery > 0)>,
                  type_list<keys::battery, keys::count, keys::joints>>);
    static_assert(std::is_same_v<keys_read_t<decltype(!(mem::label == "cup") && -mem::count < 0)>,
                                 type_list<keys::label, keys::count>>);
    static_assert(std::is_same_v<keys_read_t<decltype(isnow(mem::place == location::kitchen) ||
                                                      wasever(mem::holding && mem::place == self::target))>,
                                 type_list<keys::place, keys::holding>>);
    // A const reference to a node is a node too.
    static_assert(std::is_same_v<keys_read_t<const decltype(mem::count)&>, type_list<keys::count>>);
    CHECK(true);
}

TEST_CASE("reads_memory_v, reads_child_status_v, has_memory_query_v") {
    using borg::has_memory_query_v;
    using borg::reads_child_status_v;
    using borg::reads_memory_v;

    static_assert(reads_memory_v<decltype(mem::holding)>);
    static_assert(reads_memory_v<decltype(lit(1) < mem::count)>);
    static_assert(reads_memory_v<decltype(-mem::count)>);
    static_assert(!reads_memory_v<decltype(lit(true))>);
    static_assert(!reads_memory_v<decltype(self::urgent || child<"grab">.finished())>);
    static_assert(reads_memory_v<decltype(isnow(mem::holding))>);
    static_assert(reads_memory_v<decltype(wasever(mem::holding))>);

    static_assert(!reads_child_status_v<decltype(mem::holding)>);
    static_assert(!reads_child_status_v<decltype(isnow(mem::holding))>);
    static_assert(reads_child_status_v<decltype(child<"grab">.failed())>);
    static_assert(reads_child_status_v<decltype(child<"grab">.failed() || mem::holding)>);
    static_assert(reads_child_status_v<decltype(mem::holding && !child<"grab">.is_running())>);
    static_assert(reads_child_status_v<decltype(child<"grab">.failed() == mem::holding)>);

    static_assert(!has_memory_query_v<decltype(mem::holding && mem::visible)>);
    static_assert(!has_memory_query_v<decltype(child<"grab">.failed())>);
    static_assert(has_memory_query_v<decltype(isnow(mem::holding))>);
    static_assert(has_memory_query_v<decltype(wasever(mem::holding))>);
    static_assert(has_memory_query_v<decltype(!isnow(mem::holding))>);
    static_assert(has_memory_query_v<decltype(mem::visible || isnow(mem::holding))>);
    static_assert(has_memory_query_v<decltype(wasever(mem::holding) == true)>);
    CHECK(true);
}

TEST_CASE("condition_node and boolean_condition") {
    static_assert(borg::condition_node<decltype(mem::count)>);
    static_assert(borg::condition_node<decltype(lit(1))>);
    static_assert(borg::condition_node<decltype(self::target)>);
    static_assert(borg::condition_node<decltype(child<"grab">.failed())>);
    static_assert(borg::condition_node<decltype(isnow(mem::holding))>);
    static_assert(borg::condition_node<decltype(mem::count + 1)>);
    static_assert(!borg::condition_node<int>);
    static_assert(!borg::condition_node<bool>);
    static_assert(!borg::condition_node<decltype(child<"grab">)>);  // a child, not its status
    static_assert(!borg::condition_node<ex::maybe<bool>>);

    static_assert(borg::boolean_condition<decltype(mem::holding)>);
    static_assert(borg::boolean_condition<decltype(mem::count > 1)>);
    static_assert(borg::boolean_condition<decltype(child<"grab">.failed())>);
    static_assert(!borg::boolean_condition<decltype(mem::count)>);
    static_assert(!borg::boolean_condition<decltype(mem::count + 1)>);
    static_assert(!borg::boolean_condition<decltype(mem::label)>);
    static_assert(!borg::boolean_condition<bool>);
    CHECK(true);
}

TEST_CASE("named_condition: text, place, and holds") {
    constexpr borg::named_condition c{"m.isnow(cup.holding == true)", isnow(mem::holding == true)};
    static_assert(c.text == "m.isnow(cup.holding == true)");
    static_assert(c.where.empty());
    static_assert(std::is_same_v<decltype(c)::expression_type, decltype(isnow(mem::holding == true))>);

    constexpr borg::named_condition placed{"cup.count > 1", mem::count > 1, "behaviors.config:3:7"};
    static_assert(placed.where == "behaviors.config:3:7");
    static_assert(std::is_same_v<std::remove_const_t<decltype(placed)>,
                                 borg::named_condition<decltype(mem::count > 1)>>);

    environment env;
    CHECK_FALSE(c.holds(env));  // never written
    CHECK_FALSE(placed.holds(env));
    CHECK(borg::named_condition{"not cup.count > 1", !(mem::count > 1)}.holds(env));
    env.write<keys::holding>(true).write<keys::count>(2);
    CHECK(c.holds(env));
    CHECK(placed.holds(env));
    env.make_stale<keys::holding>();
    CHECK_FALSE(c.holds(env));
    // An unknown value does not hold.
    env.write<keys::count>(std::numeric_limits<std::int64_t>::max());
    CHECK_FALSE(borg::named_condition{"cup.count + 1 > 0", mem::count + 1 > 0}.holds(env));
    CHECK_FALSE(borg::named_condition{"cup.count + 1 <= 0", mem::count + 1 <= 0}.holds(env));
    // A bare bool key and child statuses are bool conditions too.
    CHECK_FALSE(borg::named_condition{"cup.visible", mem::visible}.holds(env));
    env.with_child(0, "grab", {.finished = true});
    CHECK(borg::named_condition{"grab.finished()", child<"grab">.finished()}.holds(env));
    CHECK(borg::named_condition{"True", lit(true)}.holds(env));
    CHECK_FALSE(borg::named_condition{"False", lit(false)}.holds(env));
}
