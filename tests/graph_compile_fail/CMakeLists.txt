# Build errors of a behavior graph that cannot run, and of user types that
# are not what borg takes (executive arguments, implementation hooks): each
# case must fail to compile with borg's message, written next to it as a
# `// expect:` line, and compile without its mistake (the control). Run by
# the harness of tests/compile_fail/harness.cmake.

# The generated header the cases include.
add_library(graph_compile_fail_header OBJECT header.cpp)
borg_generate(TARGET graph_compile_fail_header CONFIG behaviors.config NAMESPACE gcf)

include(${PROJECT_SOURCE_DIR}/tests/compile_fail/harness.cmake)
borg_add_compile_fail_cases(graph_compile_fail
  INCLUDES ${CMAKE_CURRENT_BINARY_DIR}/borg_generated/graph_compile_fail_header ${CMAKE_CURRENT_SOURCE_DIR}
  NOT_CASES header.cpp)
