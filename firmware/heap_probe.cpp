// Proof that the heap guard works: linked like the firmware, this program,
// which allocates with operator new and malloc, must fail to link with
// "undefined reference to `__wrap__Znwj'" and "`__wrap_malloc'".
#include <cstddef>
#include <cstdlib>

// Through volatile objects, so that neither allocation is optimized away.
void* (*volatile allocate)(std::size_t) = &std::malloc;
int* volatile allocated;

int main() {
    allocated = new int(42);
    return allocate(16) != nullptr ? 0 : 1;
}
