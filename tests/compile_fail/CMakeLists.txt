# tests/compile_fail: mistakes in conditions and memory written in C++ must
# not build, and must say why with borg's own static_assert message. Each
# case carries its expected message as a `// expect:` line next to its
# mistake; harness.cmake (the one harness of every compile-fail test) says
# how the cases are run.
include(${CMAKE_CURRENT_SOURCE_DIR}/harness.cmake)
borg_add_compile_fail_cases(compile_fail)
