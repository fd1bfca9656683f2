# cmake -P firmware_measure_build.cmake, from the firmware.measure_build test
# (tests/firmware/CMakeLists.txt gives every -D below): configures firmware/
# in BINARY_DIR for arm-none-eabi with -DBORG_FIRMWARE_MEASURE=ON and builds
# robot.elf only, for firmware.measure (benchmarks/firmware_measure.py).
cmake_minimum_required(VERSION 3.25)

include("${CMAKE_CURRENT_LIST_DIR}/firmware_configure.cmake")
borg_firmware_configure(firmware_measure_build "-DBORG_FIRMWARE_MEASURE=ON")
execute_process(COMMAND "${CMAKE_COMMAND}" --build "${BINARY_DIR}" --target robot --parallel 2
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "firmware_measure_build: building robot.elf (BORG_FIRMWARE_MEASURE=ON) failed:\n${out}")
endif()
message(STATUS "firmware_measure_build: ${BINARY_DIR}/robot.elf")
