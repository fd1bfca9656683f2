// Before a README snippet that uses the generated header without showing its
// #include: the header borg-gen writes for the block's config=.
#include "behaviors.hpp"
