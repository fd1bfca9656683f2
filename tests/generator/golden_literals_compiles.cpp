// The golden header of literals.config compiles on its own, first include.
#include "literals.hpp"

#include <boost/hana/size.hpp>

static_assert(decltype(boost::hana::size(golden::leaf::exceptions))::value == 4);
static_assert(golden::leaf::timeout == 1.5);
static_assert(golden::parent_cpp_declaration::children_declared);

int main() { return golden::leaf_params{}.limit == 3 ? 0 : 1; }
