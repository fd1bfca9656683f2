# tests/body_compile_fail: a Pioneer connection cannot be driven on two time
# bases. The connection owns its clock; handing update(), start() or
# connect() a time from elsewhere (the pattern of a demo that connected on
# the steady clock and then updated with seconds since its own start, so
# that the loss of SIPs was never seen) is a build error that says so. So
# are the key prefixes of a body of several Pioneers (robot_keys) that are
# missing, too few, the same twice, or declare nothing in the memory
# (two_robots_schema.hpp).
# Each case has a control that builds (see tests/compile_fail/harness.cmake).
include(${PROJECT_SOURCE_DIR}/tests/compile_fail/harness.cmake)
borg_add_compile_fail_cases(body_compile_fail NOT_CASES link.hpp)
