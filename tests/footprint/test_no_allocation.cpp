// No heap allocation after construction: a counting operator new and
// malloc (linked with --wrap) see none over thousands of ticks of the
// multi-level walk_and_grab graph, repeated runs and restarts included.
#include <cstddef>
#include <cstdlib>
#include <new>

#include <doctest/doctest.h>

#include "scenario.hpp"

namespace {
std::size_t allocations = 0;
}

extern "C" {
void* __real_malloc(std::size_t);
void* __real_calloc(std::size_t, std::size_t);
void* __real_realloc(void*, std::size_t);
void* __wrap_malloc(std::size_t n) {
    ++allocations;
    return __real_malloc(n);
}
void* __wrap_calloc(std::size_t n, std::size_t s) {
    ++allocations;
    return __real_calloc(n, s);
}
void* __wrap_realloc(void* p, std::size_t n) {
    ++allocations;
    return __real_realloc(p, n);
}
}

void* operator new(std::size_t n) {
    ++allocations;
    if (void* p = __real_malloc(n ? n : 1)) return p;
    throw std::bad_alloc{};
}
void* operator new[](std::size_t n) { return operator new(n); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

TEST_CASE("the counting allocator counts") {
    const std::size_t before = allocations;
    delete new int(1);
    std::free(std::malloc(8));
    CHECK(allocations == before + 2);
}

TEST_CASE("thousands of ticks of walk_and_grab allocate nothing") {
    scenario::world w;
    auto* exec = new scenario::executive{w};  // construction may allocate; the ticks may not
    borg::seconds t = 0;
    const std::size_t before = allocations;
    int runs = 0, finished = 0;
    std::size_t ticks = 0;
    while (ticks < 5000) {
        const int n = scenario::run_once(*exec, w, t, 200);
        ticks += static_cast<std::size_t>(n);
        ++runs;
        if (exec->status() == borg::status::finished) ++finished;
    }
    const std::size_t during = allocations - before;
    CHECK(during == 0);
    CHECK(runs > 100);
    CHECK(finished == runs);
    CHECK(w.at == robot::location::kitchen);
    delete exec;
}
