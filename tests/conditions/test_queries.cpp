// The memory queries m.isnow(e) and m.wasever(e), and child statuses.
#include <cstdint>
#include <limits>
#include <string_view>
#include <type_traits>

#include <doctest/doctest.h>

#include "test_schema.hpp"

using namespace test;
using namespace borg::conditions;
namespace ex = borg::expr;

// ---------------------------------------------------------------- isnow

TEST_CASE("isnow: the condition holds and every key it reads is fresh") {
    environment env;
    env.write<keys::holding>(true).write<keys::count>(3);
    const auto c = isnow(mem::holding == true);
    CHECK(holds(c, env));
    CHECK(holds(isnow(mem::holding), env));

    env.make_stale<keys::holding>();
    CHECK_FALSE(holds(c, env));
    CHECK(eval(c, env).known);  // false, not unknown
    CHECK(holds(!c, env));
    // Without isnow the latest value counts however old it is.
    CHECK(holds(mem::holding == true, env));

    env.write<keys::holding>(true);
    CHECK(holds(c, env));
    env.write<keys::holding>(false);
    CHECK_FALSE(holds(c, env));  // fresh, but does not hold
}

TEST_CASE("isnow: one stale key of several makes it false") {
    environment env;
    env.write<keys::holding>(true).write<keys::count>(3).write<keys::battery>(12.0);
    const auto c = isnow(mem::holding && mem::count > 2 && mem::battery > 11);
    CHECK(holds(c, env));
    env.make_stale<keys::count>();
    CHECK_FALSE(holds(c, env));
    env.write<keys::count>(3).make_stale<keys::battery>();
    CHECK_FALSE(holds(c, env));
    env.write<keys::battery>(12.0);
    CHECK(holds(c, env));

    // Every key counts, even one whose value does not decide the result.
    const auto either = isnow(mem::holding || mem::visible);
    env.write<keys::visible>(false);
    CHECK(holds(either, env));
    env.make_stale<keys::visible>();
    CHECK_FALSE(holds(either, env));
}

TEST_CASE("isnow of a key never written is false") {
    const environment env;
    CHECK_FALSE(holds(isnow(mem::holding == false), env));
    CHECK_FALSE(holds(isnow(mem::count != 1), env));
    CHECK(holds(!isnow(mem::holding), env));
}

TEST_CASE("isnow: fresh but unknown (an overflow) does not hold") {
    environment env;
    env.write<keys::count>(std::numeric_limits<std::int64_t>::max());
    CHECK_FALSE(holds(isnow(mem::count + 1 > 0), env));
    CHECK(holds(isnow(mem::count > 0), env));
}

TEST_CASE("isnow: what it reads and what it is") {
    using c = decltype(isnow(mem::holding == true && mem::count > 1));
    static_assert(std::is_same_v<ex::value_type_of_t<c>, bool>);
    static_assert(std::is_same_v<borg::keys_read_t<c>, borg::type_list<keys::holding, keys::count>>);
    static_assert(borg::reads_memory_v<c>);
    static_assert(borg::has_memory_query_v<c>);
    static_assert(!borg::reads_child_status_v<c>);
    // Inside a query the parameters may be read.
    using p = decltype(isnow(mem::place == self::target));
    static_assert(std::is_same_v<borg::keys_read_t<p>, borg::type_list<keys::place>>);
    CHECK(true);
}

TEST_CASE("isnow compares with a parameter") {
    environment env;
    env.parameters.target = location::hallway;
    env.write<keys::place>(location::hallway);
    CHECK(holds(isnow(mem::place == self::target), env));
    env.parameters.target = location::kitchen;
    CHECK_FALSE(holds(isnow(mem::place == self::target), env));
}

// ---------------------------------------------------------------- wasever

namespace {

using expected_query = decltype(borg::wasever(mem::holding == true));

/// An environment that records what wasever was asked.
struct recording_environment : environment {
    mutable int asked = 0;
    mutable bool inner_held = false;
    mutable bool type_matched = false;

    template <class Query>
    bool wasever(const Query& q) const {
        ++asked;
        inner_held = q.holds_now(*this);
        type_matched = std::is_same_v<Query, expected_query>;
        return latch;
    }
};

}  // namespace

TEST_CASE("wasever is the environment's latch for that query") {
    environment env;
    const auto c = wasever(mem::holding == true);
    env.latch = true;
    CHECK(holds(c, env));  // never written now, but the latch says it held
    env.write<keys::holding>(false);
    CHECK(holds(c, env));
    env.latch = false;
    env.write<keys::holding>(true);
    CHECK_FALSE(holds(c, env));  // holds now, but the latch says no
    CHECK(eval(c, env).known);
    CHECK(holds(!c, env));
}

TEST_CASE("wasever passes itself to env.wasever, whose holds_now evaluates the inner condition") {
    recording_environment env;
    env.write<keys::holding>(true);
    env.latch = true;
    const auto c = wasever(mem::holding == true);
    CHECK(c.eval(env).value);
    CHECK(env.asked == 1);
    CHECK(env.type_matched);
    CHECK(env.inner_held);
    env.write<keys::holding>(false);
    env.latch = false;
    CHECK_FALSE(c.eval(env).value);
    CHECK(env.asked == 2);
    CHECK_FALSE(env.inner_held);
    // holds_now is the inner condition on the latest values, freshness aside.
    env.write<keys::holding>(true).make_stale<keys::holding>();
    CHECK(c.holds_now(env));
    // An unknown inner value does not hold.
    const recording_environment empty;
    CHECK_FALSE(c.holds_now(empty));
}

TEST_CASE("wasever: what it reads and what it is") {
    using c = decltype(wasever(mem::count > 1 || mem::label == "cup"));
    static_assert(std::is_same_v<ex::value_type_of_t<c>, bool>);
    static_assert(std::is_same_v<borg::keys_read_t<c>, borg::type_list<keys::count, keys::label>>);
    static_assert(borg::reads_memory_v<c>);
    static_assert(borg::has_memory_query_v<c>);
    static_assert(!borg::reads_child_status_v<c>);
    static_assert(std::is_same_v<c, ex::wasever_query<decltype(mem::count > 1 || mem::label == "cup")>>);
    CHECK(true);
}

TEST_CASE("memory queries combine with and, or, not and child statuses") {
    environment env;
    env.write<keys::holding>(true).with_child(0, "grab", {.finished = true});
    env.latch = true;
    const auto c = isnow(mem::holding == true) && wasever(mem::visible) && child<"grab">.finished();
    CHECK(holds(c, env));
    env.make_stale<keys::holding>();
    CHECK_FALSE(holds(c, env));
    using C = decltype(c);
    static_assert(borg::reads_child_status_v<C>);
    static_assert(borg::has_memory_query_v<C>);
    static_assert(std::is_same_v<borg::keys_read_t<C>, borg::type_list<keys::holding, keys::visible>>);
}

// ---------------------------------------------------------------- child status

TEST_CASE("child statuses in every spelling") {
    static_assert(std::is_same_v<decltype(child<"grab">.finished()),
                                 ex::child_status<"grab", borg::child_query::finished>>);
    static_assert(std::is_same_v<decltype(child<"grab">.is_finished()), decltype(child<"grab">.finished())>);
    static_assert(std::is_same_v<decltype(child<"grab">.failed()),
                                 ex::child_status<"grab", borg::child_query::failed>>);
    static_assert(std::is_same_v<decltype(child<"grab">.is_failed()), decltype(child<"grab">.failed())>);
    static_assert(std::is_same_v<decltype(child<"grab">.running()),
                                 ex::child_status<"grab", borg::child_query::running>>);
    static_assert(std::is_same_v<decltype(child<"grab">.is_running()), decltype(child<"grab">.running())>);
    static_assert(decltype(child<"grab">.failed())::child_name == "grab");
    static_assert(decltype(child<"grab">.failed())::query == borg::child_query::failed);
    static_assert(std::is_same_v<decltype(borg::child<"grab">), const ex::child_ref<"grab">>);

    environment env;
    env.with_child(0, "grab", {.running = true})
        .with_child(1, "walk", {.finished = true})
        .with_child(2, "open", {.failed = true});

    CHECK(holds(child<"grab">.running(), env));
    CHECK(holds(child<"grab">.is_running(), env));
    CHECK_FALSE(holds(child<"grab">.finished(), env));
    CHECK_FALSE(holds(child<"grab">.is_finished(), env));
    CHECK_FALSE(holds(child<"grab">.failed(), env));
    CHECK_FALSE(holds(child<"grab">.is_failed(), env));

    CHECK(holds(child<"walk">.finished(), env));
    CHECK(holds(child<"walk">.is_finished(), env));
    CHECK_FALSE(holds(child<"walk">.running(), env));
    CHECK_FALSE(holds(child<"walk">.failed(), env));

    CHECK(holds(child<"open">.failed(), env));
    CHECK(holds(child<"open">.is_failed(), env));
    CHECK_FALSE(holds(child<"open">.finished(), env));
    CHECK_FALSE(holds(child<"open">.is_running(), env));

    // A child the environment does not know: nothing holds.
    CHECK_FALSE(holds(child<"other">.finished(), env));
    CHECK_FALSE(holds(child<"other">.running(), env));
    CHECK_FALSE(holds(child<"other">.failed(), env));
    // Known values: they combine like any bool.
    CHECK(eval(child<"other">.failed(), env).known);
    CHECK(holds(!child<"other">.failed(), env));
    CHECK(holds(child<"walk">.finished() && !child<"open">.finished(), env));
    CHECK(holds(child<"walk">.finished() == true, env));
    CHECK(holds(child<"grab">.running() != child<"walk">.running(), env));
}

TEST_CASE("child statuses read no memory") {
    using c = decltype(child<"grab">.finished() || child<"walk">.is_failed());
    static_assert(borg::reads_child_status_v<c>);
    static_assert(!borg::reads_memory_v<c>);
    static_assert(!borg::has_memory_query_v<c>);
    static_assert(std::is_same_v<borg::keys_read_t<c>, borg::type_list<>>);
    static_assert(std::is_same_v<ex::value_type_of_t<c>, bool>);
    static_assert(borg::reads_child_status_v<decltype(!child<"grab">.running())>);
    static_assert(borg::reads_child_status_v<decltype(mem::holding && child<"grab">.running())>);
    CHECK(true);
}
