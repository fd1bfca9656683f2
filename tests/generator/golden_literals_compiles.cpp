// The golden header of literals.config compiles on its own, first include.
#include "literals.hpp"


static_assert(decltype(golden::leaf::exceptions)::size == 4);
static_assert(golden::leaf::timeout == 1.5);
static_assert(golden::parent_cpp_declaration::children_declared);

int main() { return golden::leaf_params{}.limit == 3 ? 0 : 1; }
