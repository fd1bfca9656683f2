# borg-counts and the count guards (label guards): instructions counted by
# valgrind's callgrind for the walk_and_grab graph's tick, start, stop and
# its child grab's start and finish, and what the compilers make of the
# scaling graph of N = 100 (functions, template instantiations); each
# compared by check_counts.py with a limit of thresholds.json. Counts, not
# timers: the same figures on every run of the same build.
include(CheckIncludeFileCXX)
check_include_file_cxx(valgrind/callgrind.h BORG_HAVE_CALLGRIND_H)

if(BORG_HAVE_CALLGRIND_H)
  add_executable(borg-counts counts.cpp)
  borg_generate(TARGET borg-counts CONFIG ${PROJECT_SOURCE_DIR}/config/behaviors.config NAMESPACE robot)
  target_compile_options(borg-counts PRIVATE ${BORG_WARNINGS})
  target_include_directories(borg-counts PRIVATE ${PROJECT_SOURCE_DIR}/benchmarks)  # walk_and_grab_workload.hpp
  # every symbol bound at load time: no lazy binding in a counted region
  target_link_options(borg-counts PRIVATE -Wl,-z,now)
endif()

# The figures of thresholds.json are g++'s in Release, without sanitizers
# (the gcc Release suite of scripts/test); another build counts something else.
if(BORG_BUILD_TESTS AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_BUILD_TYPE STREQUAL "Release"
   AND NOT BORG_SANITIZE)
  set(check ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_counts.py)
  if(BORG_HAVE_CALLGRIND_H)
    set(counts_program --counts $<TARGET_FILE:borg-counts>)
  else()
    set(counts_program --counts-missing "valgrind/callgrind.h was not found when ${CMAKE_BINARY_DIR} was configured")
  endif()
  add_test(NAME counts.runtime
    COMMAND ${check} --what runtime ${counts_program}
            --built-with "${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION}")
  find_program(BORG_COUNTS_CLANGXX NAMES clang++-14 clang++)
  if(NOT BORG_COUNTS_CLANGXX)
    set(BORG_COUNTS_CLANGXX clang++)  # check_counts.py says it is missing and what to install
  endif()
  add_test(NAME counts.build
    COMMAND ${check} --what build --borg-gen $<TARGET_FILE:borg-gen>
            --gxx ${CMAKE_CXX_COMPILER} --clangxx ${BORG_COUNTS_CLANGXX})
  set_tests_properties(counts.runtime counts.build PROPERTIES LABELS guards TIMEOUT 300)
endif()
