# The walk_and_grab graph of config/behaviors.config with its executive, built
# for a Cortex-M4 as firmware would be: -Os, no exceptions, no RTTI, newlib
# nano, unused sections dropped, and no heap: any use of malloc or operator
# new fails the link (undefined reference to `__wrap_malloc' and the like).
#
# A project of its own, for the cross toolchain; borg-gen is a host program
# and comes from a host build:
#
#   cmake -S firmware -B build-fw -G Ninja \
#         -DCMAKE_TOOLCHAIN_FILE=cmake/toolchains/arm-none-eabi.cmake \
#         -DBORG_GEN=<host build>/generator/borg-gen \
#         -DBORG_INCLUDE_DIR=<repo>/include \
#         -DBORG_CONFIG=<repo>/config/behaviors.config
#   cmake --build build-fw                     # firmware.elf and robot.elf
#   cmake --build build-fw --target heap_probe # must fail: the heap guard works
#
# robot.elf is the fetch-the-cup firmware (robot/, on the board layer board/
# for QEMU's mps2-an386), its header generated from robot/behaviors.config
# and config/pioneer.config (BORG_ROBOT_CONFIG, BORG_PIONEER_CONFIG; by
# default those of this tree); scripts/firmware builds it and runs it on QEMU
# against pioneer-sim.
#
# tests/firmware runs exactly this and checks the sizes, then runs robot.elf
# on QEMU (ctest -L firmware).
cmake_minimum_required(VERSION 3.25)
project(borg_firmware LANGUAGES CXX)

if(NOT CMAKE_CROSSCOMPILING OR NOT CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  message(FATAL_ERROR
    "borg firmware: configure with a cross GCC, e.g. "
    "-DCMAKE_TOOLCHAIN_FILE=<repo>/cmake/toolchains/arm-none-eabi.cmake "
    "(the compiler is ${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER}, crosscompiling: ${CMAKE_CROSSCOMPILING})")
endif()

set(BORG_GEN "" CACHE FILEPATH "borg-gen of a host build (a cross build cannot build it)")
set(BORG_INCLUDE_DIR "" CACHE PATH "borg's runtime headers: <repo>/include")
set(BORG_CONFIG "" CACHE FILEPATH "the behaviors.config with walk_and_grab: <repo>/config/behaviors.config")
# Boost (Hana) is headers only: the host's, searched after newlib's headers
# (-idirafter; -I would put the host's libc headers before newlib's).
set(BORG_BOOST_INCLUDE_DIR "/usr/include" CACHE PATH "the directory holding boost/hana.hpp")

if(NOT BORG_GEN)
  message(FATAL_ERROR "borg firmware: BORG_GEN is not set: -DBORG_GEN=<host build>/generator/borg-gen (build it with the host toolchain first)")
elseif(NOT EXISTS "${BORG_GEN}" OR IS_DIRECTORY "${BORG_GEN}")
  message(FATAL_ERROR "borg firmware: BORG_GEN=${BORG_GEN} is not a file: build borg-gen in a host build first")
endif()
if(NOT BORG_INCLUDE_DIR)
  message(FATAL_ERROR "borg firmware: BORG_INCLUDE_DIR is not set: -DBORG_INCLUDE_DIR=<repo>/include")
elseif(NOT EXISTS "${BORG_INCLUDE_DIR}/borg/executive.hpp")
  message(FATAL_ERROR "borg firmware: BORG_INCLUDE_DIR=${BORG_INCLUDE_DIR} has no borg/executive.hpp")
endif()
if(NOT BORG_CONFIG)
  message(FATAL_ERROR "borg firmware: BORG_CONFIG is not set: -DBORG_CONFIG=<repo>/config/behaviors.config")
elseif(NOT EXISTS "${BORG_CONFIG}")
  message(FATAL_ERROR "borg firmware: BORG_CONFIG=${BORG_CONFIG} does not exist")
endif()
if(NOT EXISTS "${BORG_BOOST_INCLUDE_DIR}/boost/hana.hpp")
  message(FATAL_ERROR "borg firmware: no boost/hana.hpp in BORG_BOOST_INCLUDE_DIR=${BORG_BOOST_INCLUDE_DIR}")
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE MinSizeRel CACHE STRING "" FORCE)
endif()
option(BORG_FIRMWARE_WERROR "Treat warnings as errors" ON)

# ---------------------------------------------------------------- the generated header
set(generated_dir "${CMAKE_CURRENT_BINARY_DIR}/borg_generated")
set(generated_header "${generated_dir}/behaviors.hpp")
file(MAKE_DIRECTORY "${generated_dir}")  # borg-gen writes into existing directories only
add_custom_command(
  OUTPUT "${generated_header}"
  COMMAND "${BORG_GEN}" "${BORG_CONFIG}" -o "${generated_header}" --namespace robot
  DEPENDS "${BORG_CONFIG}" "${BORG_GEN}"
  COMMENT "borg-gen ${BORG_CONFIG}"
  VERBATIM)
add_custom_target(firmware_borg_generate DEPENDS "${generated_header}")

# ---------------------------------------------------------------- options of every target
set(firmware_compile_options
  -Os -fno-exceptions -fno-rtti -ffunction-sections -fdata-sections
  -Wall -Wextra -Wpedantic)
if(BORG_FIRMWARE_WERROR)
  list(APPEND firmware_compile_options -Werror)
endif()

# The linker script and the heap guard.
set(linker_script "${CMAKE_CURRENT_SOURCE_DIR}/cortex_m4.ld")
set(heap_symbols
  malloc _malloc_r calloc _calloc_r realloc _realloc_r
  memalign _memalign_r aligned_alloc posix_memalign
  # operator new / new[] for a 32-bit size_t: plain, nothrow, align_val_t, both
  _Znwj _Znaj
  _ZnwjRKSt9nothrow_t _ZnajRKSt9nothrow_t
  _ZnwjSt11align_val_t _ZnajSt11align_val_t
  _ZnwjSt11align_val_tRKSt9nothrow_t _ZnajSt11align_val_tRKSt9nothrow_t)
list(TRANSFORM heap_symbols PREPEND "-Wl,--wrap=" OUTPUT_VARIABLE heap_guard)

# firmware_target(<target>): Cortex-M4 firmware options, the startup code,
# the linker script and the heap guard (--wrap=<sym> with no __wrap_<sym>
# anywhere: a reference to <sym> is an undefined reference to __wrap_<sym>).
function(firmware_target target)
  target_sources(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/startup.cpp)
  target_compile_options(${target} PRIVATE ${firmware_compile_options})
  target_link_options(${target} PRIVATE
    --specs=nano.specs --specs=nosys.specs -nostartfiles
    -T${linker_script}
    -Wl,--gc-sections
    -Wl,-Map=$<TARGET_FILE_DIR:${target}>/${target}.map
    ${heap_guard})
  set_target_properties(${target} PROPERTIES SUFFIX ".elf" LINK_DEPENDS ${linker_script})
endfunction()

# ---------------------------------------------------------------- the firmware
# The tick (and start) alone in one object, whose .text is "the tick code".
add_library(firmware_tick OBJECT tick.cpp)
add_executable(firmware main.cpp $<TARGET_OBJECTS:firmware_tick>)
foreach(t IN ITEMS firmware_tick firmware)
  add_dependencies(${t} firmware_borg_generate)
  target_include_directories(${t} PRIVATE "${generated_dir}" "${BORG_INCLUDE_DIR}")
  target_compile_options(${t} PRIVATE -idirafter "${BORG_BOOST_INCLUDE_DIR}")
endforeach()
target_sources(firmware PRIVATE "${generated_header}")
firmware_target(firmware)
target_compile_options(firmware_tick PRIVATE ${firmware_compile_options})

# ---------------------------------------------------------------- the heap guard's proof
# Allocates with new and malloc; linked like the firmware, it must not link.
add_executable(heap_probe EXCLUDE_FROM_ALL heap_probe.cpp)
firmware_target(heap_probe)

# ---------------------------------------------------------------- the robot firmware
# robot.elf: firmware/robot (the fetch-the-cup task over the Pioneer client
# of borg/body) on the board layer firmware/board for QEMU's mps2-an386,
# its header generated from robot/behaviors.config and config/pioneer.config.
set(BORG_ROBOT_CONFIG "${CMAKE_CURRENT_SOURCE_DIR}/robot/behaviors.config" CACHE FILEPATH
    "the robot firmware's behaviors.config")
set(BORG_PIONEER_CONFIG "${CMAKE_CURRENT_SOURCE_DIR}/../config/pioneer.config" CACHE FILEPATH
    "the Pioneer's memory keys: <repo>/config/pioneer.config")
option(BORG_FIRMWARE_SEMIHOSTING "robot.elf: console and exit status by semihosting (QEMU; off on a core without a debugger)" ON)
option(BORG_FIRMWARE_MEASURE "robot.elf: count the core clock per control cycle (update, perception, tick) and print the counts and the stack's high-water mark at exit (firmware/measure.hpp; benchmarks/firmware_measure.py)" OFF)
foreach(f IN ITEMS "${BORG_ROBOT_CONFIG}" "${BORG_PIONEER_CONFIG}")
  if(NOT EXISTS "${f}")
    message(FATAL_ERROR "borg firmware: ${f} does not exist (BORG_ROBOT_CONFIG, BORG_PIONEER_CONFIG)")
  endif()
endforeach()
set(robot_generated_dir "${CMAKE_CURRENT_BINARY_DIR}/robot_generated")
set(robot_generated_header "${robot_generated_dir}/behaviors.hpp")
file(MAKE_DIRECTORY "${robot_generated_dir}")
add_custom_command(
  OUTPUT "${robot_generated_header}"
  COMMAND "${BORG_GEN}" "${BORG_ROBOT_CONFIG}" "${BORG_PIONEER_CONFIG}" -o "${robot_generated_header}" --namespace robot
  DEPENDS "${BORG_ROBOT_CONFIG}" "${BORG_PIONEER_CONFIG}" "${BORG_GEN}"
  COMMENT "borg-gen ${BORG_ROBOT_CONFIG} ${BORG_PIONEER_CONFIG}"
  VERBATIM)

set(board_linker_script "${CMAKE_CURRENT_SOURCE_DIR}/board/mps2_an386.ld")
add_executable(robot robot/main.cpp board/mps2_an386.cpp format.cpp "${robot_generated_header}")
target_include_directories(robot PRIVATE "${robot_generated_dir}" "${CMAKE_CURRENT_SOURCE_DIR}" "${BORG_INCLUDE_DIR}")
target_compile_options(robot PRIVATE ${firmware_compile_options} -idirafter "${BORG_BOOST_INCLUDE_DIR}")
target_compile_definitions(robot PRIVATE BORG_BOARD_SEMIHOSTING=$<BOOL:${BORG_FIRMWARE_SEMIHOSTING}>
  BORG_FIRMWARE_MEASURE=$<BOOL:${BORG_FIRMWARE_MEASURE}>)
target_link_options(robot PRIVATE
  --specs=nano.specs --specs=nosys.specs -nostartfiles
  -T${board_linker_script}
  -Wl,--gc-sections
  -Wl,-Map=$<TARGET_FILE_DIR:robot>/robot.map
  ${heap_guard})
set_target_properties(robot PROPERTIES SUFFIX ".elf" LINK_DEPENDS ${board_linker_script})

# Where the objects are, for the footprint check (tests/firmware).
file(GENERATE OUTPUT "${CMAKE_CURRENT_BINARY_DIR}/firmware_files.cmake" CONTENT
"set(FIRMWARE_TICK_OBJECT \"$<TARGET_OBJECTS:firmware_tick>\")
set(FIRMWARE_ELF \"$<TARGET_FILE:firmware>\")
set(FIRMWARE_HEAP_PROBE_ELF \"$<TARGET_FILE:heap_probe>\")
set(FIRMWARE_ROBOT_ELF \"$<TARGET_FILE:robot>\")
")
