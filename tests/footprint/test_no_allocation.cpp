// No heap allocation after construction: a counting operator new and
// malloc (linked with --wrap) see none over thousands of ticks of the
// multi-level walk_and_grab graph, repeated runs and restarts included.
// Sanitizer builds own malloc: there the runs are checked without counting.
#include <cstddef>
#include <cstdlib>
#include <new>

#include <doctest/doctest.h>

#include "scenario.hpp"

#include "allocation_count.hpp"
#ifdef BORG_COUNT_ALLOCATIONS
#include "counting_allocator.hpp"
#endif

#ifdef BORG_COUNT_ALLOCATIONS
TEST_CASE("the counting allocator counts") {
    CHECK(borg_test::counting_works());
}
#endif

TEST_CASE("thousands of ticks of walk_and_grab allocate nothing") {
    scenario::world w;
    auto* exec = new scenario::executive{w};  // construction may allocate; the ticks may not
    borg::seconds t = 0;
    const std::size_t before = borg_test::allocations();
    int runs = 0, finished = 0;
    std::size_t ticks = 0;
    while (ticks < 5000) {
        const int n = scenario::run_once(*exec, w, t, 200);
        ticks += static_cast<std::size_t>(n);
        ++runs;
        if (exec->status() == borg::status::finished) ++finished;
    }
    const std::size_t during = borg_test::allocations() - before;
    CHECK(during == 0);
    CHECK(runs > 100);
    CHECK(finished == runs);
    CHECK(w.at == robot::location::kitchen);
    delete exec;
}
