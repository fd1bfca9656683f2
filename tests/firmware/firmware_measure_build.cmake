# cmake -P firmware_measure_build.cmake, from the firmware.measure_build test
# (tests/firmware/CMakeLists.txt gives every -D below): configures firmware/
# in BINARY_DIR for arm-none-eabi with -DBORG_FIRMWARE_MEASURE=ON and builds
# robot.elf only, for firmware.measure (benchmarks/firmware_measure.py).
cmake_minimum_required(VERSION 3.25)

foreach(v SOURCE_DIR BINARY_DIR TOOLCHAIN_FILE BORG_GEN BORG_INCLUDE_DIR BORG_CONFIG GENERATOR)
  if(NOT DEFINED ${v} OR "${${v}}" STREQUAL "")
    message(FATAL_ERROR "firmware_measure_build: -D${v}=... is missing")
  endif()
endforeach()
if(NOT EXISTS "${BORG_GEN}")
  message(FATAL_ERROR "firmware_measure_build: ${BORG_GEN} does not exist: build borg-gen first (e.g. ninja borg-gen)")
endif()
foreach(e CC CXX CFLAGS CXXFLAGS CPPFLAGS LDFLAGS CMAKE_TOOLCHAIN_FILE CMAKE_BUILD_TYPE)
  unset(ENV{${e}})
endforeach()

set(configure_args
  --fresh -S "${SOURCE_DIR}" -B "${BINARY_DIR}" -G "${GENERATOR}"
  "-DCMAKE_TOOLCHAIN_FILE=${TOOLCHAIN_FILE}"
  "-DCMAKE_BUILD_TYPE=MinSizeRel"
  "-DBORG_GEN=${BORG_GEN}"
  "-DBORG_INCLUDE_DIR=${BORG_INCLUDE_DIR}"
  "-DBORG_CONFIG=${BORG_CONFIG}"
  "-DBORG_FIRMWARE_MEASURE=ON")
if(ARM_NONE_EABI_ROOT)
  list(APPEND configure_args "-DARM_NONE_EABI_ROOT=${ARM_NONE_EABI_ROOT}")
endif()
if(MAKE_PROGRAM)
  list(APPEND configure_args "-DCMAKE_MAKE_PROGRAM=${MAKE_PROGRAM}")
endif()
execute_process(COMMAND "${CMAKE_COMMAND}" ${configure_args}
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "firmware_measure_build: configuring ${SOURCE_DIR} for arm-none-eabi failed:\n${out}")
endif()
execute_process(COMMAND "${CMAKE_COMMAND}" --build "${BINARY_DIR}" --target robot --parallel 2
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "firmware_measure_build: building robot.elf (BORG_FIRMWARE_MEASURE=ON) failed:\n${out}")
endif()
message(STATUS "firmware_measure_build: ${BINARY_DIR}/robot.elf")
