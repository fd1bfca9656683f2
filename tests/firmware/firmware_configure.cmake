# Included by firmware_footprint.cmake and firmware_measure_build.cmake (cmake -P
# scripts): checks the -D variables every firmware sub-build needs and configures
# firmware/ in BINARY_DIR for arm-none-eabi with the host's borg-gen.
#
#   borg_firmware_configure(<who> [<more -D options>...])
#
# <who> names the script in its messages; the host's compiler settings are not
# the target's, so CC, CXX, their flags and CMAKE_TOOLCHAIN_FILE are unset first.
function(borg_firmware_configure who)
  foreach(v SOURCE_DIR BINARY_DIR TOOLCHAIN_FILE BORG_GEN BORG_INCLUDE_DIR BORG_CONFIG GENERATOR)
    if(NOT DEFINED ${v} OR "${${v}}" STREQUAL "")
      message(FATAL_ERROR "${who}: -D${v}=... is missing")
    endif()
  endforeach()
  if(NOT EXISTS "${BORG_GEN}")
    message(FATAL_ERROR "${who}: ${BORG_GEN} does not exist: build borg-gen first (e.g. ninja borg-gen)")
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
    ${ARGN})
  if(ARM_NONE_EABI_ROOT)
    list(APPEND configure_args "-DARM_NONE_EABI_ROOT=${ARM_NONE_EABI_ROOT}")
  endif()
  if(MAKE_PROGRAM)
    list(APPEND configure_args "-DCMAKE_MAKE_PROGRAM=${MAKE_PROGRAM}")
  endif()
  execute_process(COMMAND "${CMAKE_COMMAND}" ${configure_args}
    RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${who}: configuring ${SOURCE_DIR} for arm-none-eabi failed:\n${out}")
  endif()
endfunction()
