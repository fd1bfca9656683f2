// borg_test::allocations(): the heap allocations counted so far by
// counting_allocator.hpp, which exactly one file of the program includes
// when BORG_COUNT_ALLOCATIONS is defined (see borg_count_allocations()).
//
// Counting is valid in optimized builds too: the optimizer may remove an
// allocation whose memory is never observed (a new-expression paired with
// its delete, malloc paired with free), so a check that allocates on
// purpose hands the pointer to keep_allocation() first, and allocations()
// reads the counter behind a compiler barrier.
#pragma once

#include <cstddef>

namespace borg_test {

/// Makes `p` (and the memory it points to) observable: the allocation that
/// produced it cannot be elided, however its pointer is used afterwards.
inline void keep_allocation(const void* p) noexcept { asm volatile("" : : "g"(p) : "memory"); }

#ifdef BORG_COUNT_ALLOCATIONS
inline std::size_t allocation_count = 0;
/// Heap allocations so far. The barrier keeps the read where it is written:
/// a compiler that takes malloc for a function that touches no program
/// memory may not fold a read after an allocation into the one before it.
inline std::size_t allocations() noexcept {
    asm volatile("" : : : "memory");
    return allocation_count;
}
#else
/// Not counted (sanitizer builds own malloc): always 0.
inline std::size_t allocations() noexcept { return 0; }
#endif
}  // namespace borg_test
