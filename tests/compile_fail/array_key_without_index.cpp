// A whole array key compared with a number.
#include "array_schema.hpp"

using namespace cfa;

// expect: borg condition: an array memory key is not a value; compare one element of it
#ifdef BORG_EXPECT_FAILURE
constexpr auto c = mem::sonar < 0.4;
#else
constexpr auto c = mem::sonar[mem::which] < 0.4;
#endif

int main() { return c.is_condition_node ? 0 : 1; }
