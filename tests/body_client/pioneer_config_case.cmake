# One call of borg_pioneer_config (cmake/borg_generate.cmake) in script mode,
# for the tests of its refusals (tests/body_client/CMakeLists.txt):
#   cmake -DPREFIX=<prefix> -DFRAGMENT=<a [memory] fragment> -DWORK=<dir> -P pioneer_config_case.cmake
# The copy goes under WORK; what the helper says is the test's output.
set(CMAKE_CURRENT_BINARY_DIR "${WORK}")
set(BORG_PIONEER_CONFIG "${FRAGMENT}")
include("${CMAKE_CURRENT_LIST_DIR}/../../cmake/borg_generate.cmake")
borg_pioneer_config("${PREFIX}" copy)
message(STATUS "borg_pioneer_config wrote ${copy}")
