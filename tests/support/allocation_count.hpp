// borg_test::allocations(): the heap allocations counted so far by
// counting_allocator.hpp, which exactly one file of the program includes
// when BORG_COUNT_ALLOCATIONS is defined (see borg_count_allocations()).
#pragma once

#include <cstddef>

namespace borg_test {
#ifdef BORG_COUNT_ALLOCATIONS
inline std::size_t allocation_count = 0;
/// Heap allocations so far.
inline std::size_t allocations() noexcept { return allocation_count; }
#else
/// Not counted (sanitizer builds own malloc): always 0.
inline std::size_t allocations() noexcept { return 0; }
#endif
}  // namespace borg_test
