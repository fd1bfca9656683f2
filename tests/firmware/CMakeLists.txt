# firmware_footprint: firmware/ (walk_and_grab and its executive) built for a
# Cortex-M4 with arm-none-eabi-g++, with this build's borg-gen; the heap guard
# must refuse heap_probe, and the tick code and the borg state must stay
# within their limits (see firmware_footprint.cmake). Build borg-gen first:
#   ninja borg-gen && ctest -L firmware -V

find_program(BORG_ARM_NONE_EABI_GXX arm-none-eabi-g++)
if(NOT BORG_ARM_NONE_EABI_GXX)
  message(STATUS "borg: the firmware test (firmware_footprint) is not built: arm-none-eabi-g++ was not found "
                 "(Debian: gcc-arm-none-eabi libstdc++-arm-none-eabi-newlib, see scripts/setup)")
  return()
endif()
get_filename_component(arm_bin "${BORG_ARM_NONE_EABI_GXX}" DIRECTORY)
get_filename_component(arm_root "${arm_bin}" DIRECTORY)
find_program(BORG_ARM_NONE_EABI_SIZE arm-none-eabi-size HINTS "${arm_bin}" NO_DEFAULT_PATH)
find_program(BORG_ARM_NONE_EABI_NM arm-none-eabi-nm HINTS "${arm_bin}" NO_DEFAULT_PATH)
if(NOT BORG_ARM_NONE_EABI_SIZE OR NOT BORG_ARM_NONE_EABI_NM)
  message(STATUS "borg: the firmware test (firmware_footprint) is not built: ${arm_bin} has arm-none-eabi-g++ "
                 "but not arm-none-eabi-size and arm-none-eabi-nm (binutils-arm-none-eabi)")
  return()
endif()

set(BORG_FIRMWARE_TEXT_LIMIT 8192 CACHE STRING "firmware_footprint: tick.cpp's .text must be smaller (bytes)")
set(BORG_FIRMWARE_STATE_LIMIT 1536 CACHE STRING
    "firmware_footprint: the borg state (tick.cpp's .data + .bss, and the executive) must be smaller (bytes)")

add_test(NAME firmware_footprint
  COMMAND ${CMAKE_COMMAND}
    -DSOURCE_DIR=${PROJECT_SOURCE_DIR}/firmware
    -DBINARY_DIR=${CMAKE_CURRENT_BINARY_DIR}/build
    -DTOOLCHAIN_FILE=${PROJECT_SOURCE_DIR}/cmake/toolchains/arm-none-eabi.cmake
    -DARM_NONE_EABI_ROOT=${arm_root}
    -DBORG_GEN=$<TARGET_FILE:borg-gen>
    -DBORG_INCLUDE_DIR=${PROJECT_SOURCE_DIR}/include
    -DBORG_CONFIG=${PROJECT_SOURCE_DIR}/config/behaviors.config
    -DGENERATOR=${CMAKE_GENERATOR}
    -DMAKE_PROGRAM=${CMAKE_MAKE_PROGRAM}
    -DSIZE=${BORG_ARM_NONE_EABI_SIZE}
    -DNM=${BORG_ARM_NONE_EABI_NM}
    -DTEXT_LIMIT=${BORG_FIRMWARE_TEXT_LIMIT}
    -DSTATE_LIMIT=${BORG_FIRMWARE_STATE_LIMIT}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/firmware_footprint.cmake)
set_tests_properties(firmware_footprint PROPERTIES LABELS firmware TIMEOUT 900)

# firmware.qemu_task, firmware.qemu_noise, firmware.qemu_sim_gone: robot.elf (built by
# firmware_footprint's build, the fixture firmware_build) on QEMU's mps2-an386 against
# pioneer-sim over TCP, run by qemu_run.py (see its top): the task done as the simulator
# reports it, the same on a noisy line, and a simulator killed mid-run. firmware.qemu_cut_mid_sip,
# _cut_at_grip, _cut_in_handshake: pioneer-sim cuts the link (--cut-mid-sip, --cut-after-command)
# while the robot drives, as it closes the gripper, and in the handshake; firmware.qemu_rate_5hz,
# _rate_sim_50ms: the task at another tick rate (-append "--tick-hz 5") and SIP cycle (--cycle-ms 50);
# firmware.qemu_bad_tick_rate: a refused command line (exit 4).
find_program(BORG_QEMU_SYSTEM_ARM qemu-system-arm)
find_package(Python3 COMPONENTS Interpreter)
if(NOT BORG_QEMU_SYSTEM_ARM OR NOT Python3_Interpreter_FOUND)
  message(STATUS "borg: the firmware tests on QEMU (firmware.qemu_*) are not built: qemu-system-arm or python3 "
                 "was not found (Debian: qemu-system-arm python3, see scripts/setup)")
  return()
endif()
set_tests_properties(firmware_footprint PROPERTIES FIXTURES_SETUP firmware_build)
foreach(case task noise sim_gone cut_mid_sip cut_at_grip cut_in_handshake rate_5hz rate_sim_50ms bad_tick_rate)
  add_test(NAME firmware.qemu_${case}
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/qemu_run.py --case ${case}
      --sim $<TARGET_FILE:pioneer-sim>
      --world ${PROJECT_SOURCE_DIR}/sim/worlds/apartment.world
      --qemu ${BORG_QEMU_SYSTEM_ARM}
      --elf ${CMAKE_CURRENT_BINARY_DIR}/build/robot.elf
      --timeout 300)
  set_tests_properties(firmware.qemu_${case} PROPERTIES LABELS firmware TIMEOUT 420
    FIXTURES_REQUIRED firmware_build)
endforeach()

# firmware.measure: robot.elf built again with -DBORG_FIRMWARE_MEASURE=ON (its own sub-build,
# the fixture firmware_measure_build) and run on QEMU under -icount shift=0,sleep=on against
# pioneer-sim by benchmarks/firmware_measure.py --check: the task done, no heap, the stack
# within its capacity, every figure measured and printed. The targets of benchmarks/README.md
# (worst control cycle, borg's flash and RAM) are not met yet: `--targets` checks them too.
# The counts are instructions, deterministic but for what the real-time simulator sends when.
add_test(NAME firmware.measure_build
  COMMAND ${CMAKE_COMMAND}
    -DSOURCE_DIR=${PROJECT_SOURCE_DIR}/firmware
    -DBINARY_DIR=${CMAKE_CURRENT_BINARY_DIR}/build-measure
    -DTOOLCHAIN_FILE=${PROJECT_SOURCE_DIR}/cmake/toolchains/arm-none-eabi.cmake
    -DARM_NONE_EABI_ROOT=${arm_root}
    -DBORG_GEN=$<TARGET_FILE:borg-gen>
    -DBORG_INCLUDE_DIR=${PROJECT_SOURCE_DIR}/include
    -DBORG_CONFIG=${PROJECT_SOURCE_DIR}/config/behaviors.config
    -DGENERATOR=${CMAKE_GENERATOR}
    -DMAKE_PROGRAM=${CMAKE_MAKE_PROGRAM}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/firmware_measure_build.cmake)
set_tests_properties(firmware.measure_build PROPERTIES LABELS firmware TIMEOUT 600
  FIXTURES_SETUP firmware_measure_build)
add_test(NAME firmware.measure
  COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/benchmarks/firmware_measure.py --check
    --sim $<TARGET_FILE:pioneer-sim>
    --world ${PROJECT_SOURCE_DIR}/sim/worlds/apartment.world
    --qemu ${BORG_QEMU_SYSTEM_ARM}
    --elf ${CMAKE_CURRENT_BINARY_DIR}/build-measure/robot.elf
    --nm ${BORG_ARM_NONE_EABI_NM} --size ${BORG_ARM_NONE_EABI_SIZE}
    --timeout 300)
set_tests_properties(firmware.measure PROPERTIES LABELS firmware TIMEOUT 420
  FIXTURES_REQUIRED firmware_measure_build)
