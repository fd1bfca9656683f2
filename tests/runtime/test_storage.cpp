// The executive is one object of known size; the implementations of one
// behavior share storage; nothing is allocated after construction.
#include "implementations.hpp"

#include <atomic>
#include <cstddef>
#include <cstdlib>
#include <new>
#include <type_traits>

#include <doctest/doctest.h>

namespace {
std::atomic<std::size_t> allocations{0};
}  // namespace

// Counts every allocation of the program (the test compares counts around ticks).
void* operator new(std::size_t size) {
    ++allocations;
    if (void* p = std::malloc(size ? size : 1)) return p;
    throw std::bad_alloc{};
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

TEST_CASE("sizeof the executive is a compile-time constant; implementations of one behavior share storage") {
    using big_exec = borg::executive<rt::big>;
    using a2_exec = borg::executive<rt::walk_and_grab, borg::no_body, borg::trace_recorder<128>>;
    constexpr std::size_t big_size = std::integral_constant<std::size_t, sizeof(big_exec)>::value;
    constexpr std::size_t a2_size = std::integral_constant<std::size_t, sizeof(a2_exec)>::value;
    static_assert(big_size > 0 && a2_size > 0);
    static_assert(sizeof(rt::big_a) >= 4096 && sizeof(rt::big_b) >= 4096);
    // one variant, not one member per implementation
    static_assert(sizeof(borg::behavior_instance<rt::big>) < sizeof(rt::big_a) + sizeof(rt::big_b));
    static_assert(sizeof(borg::behavior_instance<rt::big>) >= sizeof(rt::big_b));
    static_assert(big_size < sizeof(rt::big_a) + sizeof(rt::big_b));
    MESSAGE("sizeof(executive<big>) = " << big_size << ", sizeof(executive<walk_and_grab>) = " << a2_size);

    // both implementations run in that storage, one after the other
    big_exec exec;
    exec.start();
    CHECK(exec.root().implementation_name() == "big_a");
    exec.tick(0.0);
    exec.tick(0.1);
    exec.start();
    CHECK(exec.root().implementation_name() == "big_b");
    exec.tick(0.2);
    CHECK(exec.status() == borg::status::running);
}

TEST_CASE("nothing is allocated by start, tick, restart or stop") {
    rtt::reset();
    borg::executive<rt::big> big;
    borg::executive<rt::learn_parent, borg::no_body, borg::trace_recorder<16>> learn;
    const std::size_t before = allocations.load();
    big.start();
    learn.start();
    for (int i = 0; i != 20; ++i) {
        const double t = i * 0.5;
        learn.memory().write<rt::keys::learn_done>(i % 4 == 3, t);
        learn.memory().write<rt::keys::learn_boom>(i % 7 == 5, t);
        rtt::ctl.restart_student = i % 4 == 0;
        rtt::ctl.stop_student = i % 9 == 8;
        big.tick(t);
        learn.tick(t);
        if (i == 10) big.start();
    }
    big.stop();
    learn.stop();
    CHECK(allocations.load() == before);
    CHECK(learn.observer().size() > 0);
}

TEST_CASE("an implementation object lives exactly as long as its run: built at the start, destroyed at its end") {
    const int& alive = rt::life_counter::alive;
    const int& built = rt::life_counter::built;
    REQUIRE(alive == 0);
    // trivially destructible instances need no destructor; others destroy what is alive
    static_assert(std::is_trivially_destructible_v<borg::behavior_instance<rt::big>>);
    static_assert(!std::is_trivially_destructible_v<borg::behavior_instance<rt::lifetime>>);
    static_assert(!std::is_trivially_destructible_v<borg::behavior_instance<rt::lifetime_parent>>);
    {
        borg::executive<rt::lifetime> exec;
        auto& m = exec.memory();
        exec.start();
        CHECK(alive == 1);  // built by the start
        exec.tick(0.0);
        REQUIRE(exec.status() == borg::status::running);
        const std::string_view first = exec.root().implementation_name();
        const int built_before_retry = built;

        // an exception fails it; retry_next replaces it by the other implementation
        m.write<rt::keys::life_boom>(true, 1.0);
        exec.tick(1.0);
        REQUIRE(exec.status() == borg::status::running);
        CHECK(exec.root().implementation_name() != first);
        CHECK(alive == 1);
        CHECK(built == built_before_retry + 1);

        // stopped: destroyed
        exec.stop();
        CHECK(exec.status() == borg::status::stopped);
        CHECK(alive == 0);

        // started again, then started while running: the running one is destroyed first
        m.write<rt::keys::life_boom>(false, 2.0);
        exec.start();
        exec.tick(2.0);
        CHECK(alive == 1);
        exec.start();
        CHECK(alive == 1);
        CHECK(built == built_before_retry + 3);

        // finished: destroyed
        m.write<rt::keys::life_done>(true, 3.0);
        exec.tick(3.0);
        CHECK(exec.status() == borg::status::finished);
        CHECK(alive == 0);

        exec.start();  // left running for the executive's destructor
        CHECK(alive == 1);
    }
    CHECK(alive == 0);  // the executive destroyed the one alive

    {
        borg::executive<rt::lifetime_parent> exec;
        auto& m = exec.memory();
        exec.start();
        exec.tick(0.0);
        CHECK(alive == 2);  // the parent's implementation and its child's
        REQUIRE(exec.find("lifetime_parent/life")->status == borg::status::running);
        m.write<rt::keys::life_done>(true, 1.0);
        exec.tick(1.0);
        CHECK(exec.find("lifetime_parent/life")->status == borg::status::finished);
        CHECK(alive == 1);  // the child's is gone, the parent's runs on
        m.write<rt::keys::life_done>(false, 2.0);
        exec.start();  // restarted: the parent's destroyed and rebuilt, a new child built
        exec.tick(2.0);
        CHECK(alive == 2);
    }
    CHECK(alive == 0);  // parent and child, destroyed with the executive
}
