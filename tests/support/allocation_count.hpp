// borg_test::allocations(): the heap allocations counted so far by
// counting_allocator.hpp, which exactly one file of the program includes.
#pragma once

#include <cstddef>

namespace borg_test {
inline std::size_t allocation_count = 0;
/// Heap allocations so far.
inline std::size_t allocations() noexcept { return allocation_count; }
}  // namespace borg_test
