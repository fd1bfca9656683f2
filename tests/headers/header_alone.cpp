// A translation unit that includes one public header and nothing else:
// BORG_HEADER names it (-DBORG_HEADER="<borg/memory.hpp>"). The header must
// bring everything it uses, compile warning-free, and keep its include
// guard (it is included twice). Compiled once per public header by
// tests/headers/CMakeLists.txt, with every compiler and -std of the matrix.
#ifndef BORG_HEADER
#error "compile with -DBORG_HEADER=<borg/the_header.hpp>"
#endif

#include BORG_HEADER
#include BORG_HEADER
