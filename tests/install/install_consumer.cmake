# The install test (cmake -P): borg as a user gets it.
#   -DSETTINGS=<file>  written by tests/install/CMakeLists.txt: BUILD_DIR,
#                      SOURCE, WORK, GENERATOR, CXX_COMPILER, ... of the build
#   -DCONFIG=<config>  the configuration under test ($<CONFIG>), may be empty
# 1. `cmake --install` the build tree into a fresh prefix under WORK.
# 2. Copy the consumer project, configure it against that prefix only, build
#    it, run it, check its line.
# 3. Add a behavior to the copied behaviors.config, build: the header must be
#    made again and the program must now list the new behavior.
# 4. Put an error in the config, build: the build must fail with borg-gen's
#    behaviors.config:LINE:COL: error: message; the old header stays.
# 5. Repair the config, build: it must work again.
include("${SETTINGS}")

set(prefix "${WORK}/prefix")
set(src "${WORK}/src")
set(bin "${WORK}/build")
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")

# fail(<message>): ends the test with what failed (printed as it is:
# FATAL_ERROR would rewrap the build output).
function(fail text)
  message(NOTICE "install_consumer: FAILED: ${text}")
  message(FATAL_ERROR "install_consumer failed (see above)")
endfunction()

# run_status(<step> <command...>): runs the command; leaves its output (stdout
# and stderr) in ${step}_output and its exit status in ${step}_result.
# run(<step> <command...>): the same, but fails with the output unless the
# status is 0.
function(run_status step)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE result OUTPUT_VARIABLE out ERROR_VARIABLE err)
  list(JOIN ARGN " " command)
  set(${step}_output "${out}${err}" PARENT_SCOPE)
  set(${step}_result "${result}" PARENT_SCOPE)
  set(${step}_command "${command}" PARENT_SCOPE)
endfunction()
function(run step)
  run_status(${step} ${ARGN})
  if(NOT "${${step}_result}" STREQUAL "0")
    fail("${step} failed (status ${${step}_result})\n  command: ${${step}_command}\n---- output ----\n${${step}_output}----------------")
  endif()
  set(${step}_output "${${step}_output}" PARENT_SCOPE)
endfunction()

# --config for `cmake --install` and `cmake --build` (multi-config generators).
set(config_args "")
if(CONFIG)
  set(config_args --config "${CONFIG}")
endif()

# ---------------------------------------------------------------- 1. install
run(install "${CMAKE_COMMAND}" --install "${BUILD_DIR}" --prefix "${prefix}" ${config_args})
foreach(want include/borg/generated.hpp include/borg/expr/named_condition.hpp)
  if(NOT EXISTS "${prefix}/${want}")
    fail("cmake --install did not install ${want}\n${install_output}")
  endif()
endforeach()
file(GLOB_RECURSE package_config "${prefix}/*/borgConfig.cmake")
file(GLOB_RECURSE borg_gen "${prefix}/*/borg-gen" "${prefix}/*/borg-gen.exe")
if(NOT package_config OR NOT borg_gen)
  fail("cmake --install did not install borgConfig.cmake and borg-gen:\n${install_output}")
endif()

# ---------------------------------------------------------------- 2. configure, build, run
file(COPY "${SOURCE}/" DESTINATION "${src}")
# The settings go in an initial cache (-C): CMAKE_PREFIX_PATH is a list, and
# a list does not survive as one command-line argument here.
set(prefix_path "${prefix}" ${PREFIX_PATH})
string(CONCAT cache
  "set(CMAKE_CXX_COMPILER [[${CXX_COMPILER}]] CACHE FILEPATH \"\")\n"
  "set(CMAKE_CXX_FLAGS [[${CXX_FLAGS}]] CACHE STRING \"\")\n"
  "set(CMAKE_PREFIX_PATH [[${prefix_path}]] CACHE STRING \"\")\n"
  # Only the fresh prefix may provide borg: no package registries.
  "set(CMAKE_FIND_USE_PACKAGE_REGISTRY OFF CACHE BOOL \"\")\n"
  "set(CMAKE_FIND_USE_SYSTEM_PACKAGE_REGISTRY OFF CACHE BOOL \"\")\n")
if(MAKE_PROGRAM)
  string(APPEND cache "set(CMAKE_MAKE_PROGRAM [[${MAKE_PROGRAM}]] CACHE FILEPATH \"\")\n")
endif()
if(BOOST_DIR)
  string(APPEND cache "set(Boost_DIR [[${BOOST_DIR}]] CACHE PATH \"\")\n")
endif()
if(CONFIG)
  string(APPEND cache "set(CMAKE_BUILD_TYPE [[${CONFIG}]] CACHE STRING \"\")\n")
endif()
file(WRITE "${WORK}/initial_cache.cmake" "${cache}")
set(configure_args -C "${WORK}/initial_cache.cmake" -S "${src}" -B "${bin}" -G "${GENERATOR}")
if(GENERATOR_PLATFORM)
  list(APPEND configure_args -A "${GENERATOR_PLATFORM}")
endif()
if(GENERATOR_TOOLSET)
  list(APPEND configure_args -T "${GENERATOR_TOOLSET}")
endif()
run(configure "${CMAKE_COMMAND}" ${configure_args})

# The borg found must be the one just installed.
file(STRINGS "${bin}/CMakeCache.txt" borg_dir REGEX "^borg_DIR:")
string(REGEX REPLACE "^borg_DIR:[A-Z]+=" "" borg_dir "${borg_dir}")
file(REAL_PATH "${prefix}" real_prefix)
file(REAL_PATH "${borg_dir}" real_borg_dir)
string(FIND "${real_borg_dir}/" "${real_prefix}/" at)
if(NOT at EQUAL 0)
  fail("find_package(borg) found ${borg_dir}, not the package installed in ${prefix}")
endif()

set(header "${bin}/borg_generated/consumer/behaviors.hpp")
set(build_command "${CMAKE_COMMAND}" --build "${bin}" ${config_args})

# find_program runs the consumer wherever the generator put it (Debug/ ...).
function(run_consumer step expected)
  find_program(program consumer PATHS "${bin}" "${bin}/${CONFIG}" NO_DEFAULT_PATH NO_CACHE)
  if(NOT program)
    fail("${step}: the build made no consumer program in ${bin}")
  endif()
  run(${step} "${program}")
  if(NOT "${${step}_output}" STREQUAL "${expected}\n")
    fail("${step}: the consumer printed\n  '${${step}_output}'\nexpected\n  '${expected}'")
  endif()
endfunction()

run(build "${build_command}")
if(NOT EXISTS "${header}")
  fail("the build made no header ${header}:\n${build_output}")
endif()
run_consumer(run "consumer: 2 behaviors: switch_on paint; paint(green, front)")

# ---------------------------------------------------------------- 3. change the config
# Timestamps of the build's outputs and of the edit must differ even on file
# systems that count whole seconds.
execute_process(COMMAND "${CMAKE_COMMAND}" -E sleep 1.1)
file(READ "${src}/behaviors.config" original)
string(REGEX MATCHALL "\n" newlines "${original}")
list(LENGTH newlines original_lines)
set(blink_postcondition "postcondition = \"m.isnow(lamp.on == false)\"")
file(APPEND "${src}/behaviors.config"
  "\n"
  "[blink]\n"
  "description   = \"Blink the lamp.\"\n"
  "params        = { times = \"int\" }\n"
  "${blink_postcondition}\n"
  "timeout       = 1.0\n")
math(EXPR postcondition_line "${original_lines} + 5")

run(rebuild "${build_command}")
string(FIND "${rebuild_output}" "borg-gen" at)
if(at EQUAL -1)
  fail("changing behaviors.config did not run borg-gen again:\n${rebuild_output}")
endif()
file(READ "${header}" text)
string(FIND "${text}" "struct blink {" at)
if(at EQUAL -1)
  fail("the header ${header} was not made again: it has no 'struct blink {'")
endif()
run_consumer(rerun "consumer: 3 behaviors: switch_on paint blink; paint(green, front)")

# ---------------------------------------------------------------- 4. an error in the config
execute_process(COMMAND "${CMAKE_COMMAND}" -E sleep 1.1)
file(READ "${src}/behaviors.config" good)
string(REPLACE "${blink_postcondition}" "postcondition = \"m.isnow(lamp.of == false)\"" bad "${good}")
file(WRITE "${src}/behaviors.config" "${bad}")

run_status(broken "${build_command}")
if("${broken_result}" STREQUAL "0")
  fail("the build with an error in behaviors.config did not fail:\n${broken_output}")
endif()
# `postcondition = "m.isnow(` is 25 characters: lamp.of starts in column 26.
set(want "behaviors.config:${postcondition_line}:26: error: undeclared memory key 'lamp.of'")
string(FIND "${broken_output}" "${want}" at)
if(at EQUAL -1)
  fail("the failed build does not say\n  ${want}\n---- output ----\n${broken_output}----------------")
endif()
file(READ "${header}" after)
if(NOT after STREQUAL text)
  fail("the failed borg-gen changed the header ${header}")
endif()

# ---------------------------------------------------------------- 5. repaired
execute_process(COMMAND "${CMAKE_COMMAND}" -E sleep 1.1)
file(WRITE "${src}/behaviors.config" "${good}")
run(repaired "${build_command}")
run_consumer(run_repaired "consumer: 3 behaviors: switch_on paint blink; paint(green, front)")

message(STATUS "install_consumer: installed, built, regenerated, and the error reported - all as expected")
