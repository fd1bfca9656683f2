// Counts every heap allocation of the program: a replaced operator new, and
// malloc/calloc/realloc when the program is linked with
// -Wl,--wrap=malloc -Wl,--wrap=calloc -Wl,--wrap=realloc (see
// borg_count_allocations() in tests/CMakeLists.txt). Include it in exactly
// one file of a test program; read borg_test::allocations() (other files
// include allocation_count.hpp). A program that relies on the count checks
// first that borg_test::counting_works().
#pragma once

#include <cstddef>
#include <cstdlib>
#include <new>

#include "allocation_count.hpp"

extern "C" {
void* __real_malloc(std::size_t);
void* __real_calloc(std::size_t, std::size_t);
void* __real_realloc(void*, std::size_t);
void* __wrap_malloc(std::size_t n) {
    ++borg_test::allocation_count;
    return __real_malloc(n);
}
void* __wrap_calloc(std::size_t n, std::size_t s) {
    ++borg_test::allocation_count;
    return __real_calloc(n, s);
}
void* __wrap_realloc(void* p, std::size_t n) {
    ++borg_test::allocation_count;
    return __real_realloc(p, n);
}
}

// These operators are the allocator: operator new takes from malloc, delete gives back with free.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
#endif
void* operator new(std::size_t n) {
    ++borg_test::allocation_count;
    if (void* p = __real_malloc(n ? n : 1)) return p;
    std::abort();  // out of memory in a test: no exceptions needed
}
void* operator new[](std::size_t n) { return operator new(n); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif

namespace borg_test {

/// The counter's self-check: one new-expression and one malloc, each kept
/// from the optimizer by keep_allocation(), count exactly two allocations.
/// False means the program was not linked as borg_count_allocations() links
/// it (no --wrap, or operator new not replaced), in any build type.
inline bool counting_works() noexcept {
    const std::size_t before = allocations();
    int* n = new int(1);
    keep_allocation(n);
    delete n;
    void* m = std::malloc(8);
    keep_allocation(m);
    std::free(m);
    return allocations() == before + 2;
}

}  // namespace borg_test
