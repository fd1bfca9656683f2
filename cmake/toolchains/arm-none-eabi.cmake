# Bare-metal Cortex-M4 (hard float, FPv4-SP) with the GNU Arm Embedded
# toolchain (Debian: gcc-arm-none-eabi libstdc++-arm-none-eabi-newlib).
#
#   cmake -S firmware -B build-fw \
#         -DCMAKE_TOOLCHAIN_FILE=cmake/toolchains/arm-none-eabi.cmake ...
#
# The tools are found on PATH, or in ARM_NONE_EABI_ROOT/bin when that is set
# (a cache variable or an environment variable). newlib's C library comes
# with the compiler; nothing here chooses specs (nano, nosys) or a linker
# script: that is the project's business.

set(CMAKE_SYSTEM_NAME Generic)
set(CMAKE_SYSTEM_PROCESSOR arm)

if(NOT ARM_NONE_EABI_ROOT AND DEFINED ENV{ARM_NONE_EABI_ROOT})
  set(ARM_NONE_EABI_ROOT "$ENV{ARM_NONE_EABI_ROOT}")
endif()
set(ARM_NONE_EABI_ROOT "${ARM_NONE_EABI_ROOT}" CACHE PATH
    "Where the arm-none-eabi toolchain is installed (its bin/ holds arm-none-eabi-g++); empty: PATH")
# try_compile projects see the same root.
list(APPEND CMAKE_TRY_COMPILE_PLATFORM_VARIABLES ARM_NONE_EABI_ROOT)

if(ARM_NONE_EABI_ROOT)
  set(_arm_prefix "${ARM_NONE_EABI_ROOT}/bin/arm-none-eabi-")
else()
  set(_arm_prefix "arm-none-eabi-")
endif()

set(CMAKE_C_COMPILER   ${_arm_prefix}gcc)
set(CMAKE_CXX_COMPILER ${_arm_prefix}g++)
set(CMAKE_ASM_COMPILER ${_arm_prefix}gcc)
set(CMAKE_AR           ${_arm_prefix}ar CACHE FILEPATH "")
set(CMAKE_RANLIB       ${_arm_prefix}ranlib CACHE FILEPATH "")
set(CMAKE_OBJCOPY      ${_arm_prefix}objcopy CACHE FILEPATH "")
set(CMAKE_OBJDUMP      ${_arm_prefix}objdump CACHE FILEPATH "")
set(CMAKE_NM           ${_arm_prefix}nm CACHE FILEPATH "")
set(CMAKE_SIZE         ${_arm_prefix}size CACHE FILEPATH "arm-none-eabi-size")

# A test program cannot be linked without the project's startup code and
# linker script: the compiler checks build a static library instead.
set(CMAKE_TRY_COMPILE_TARGET_TYPE STATIC_LIBRARY)

set(ARM_CORTEX_M4_FLAGS "-mcpu=cortex-m4 -mthumb -mfloat-abi=hard -mfpu=fpv4-sp-d16")
set(CMAKE_C_FLAGS_INIT   "${ARM_CORTEX_M4_FLAGS}")
set(CMAKE_CXX_FLAGS_INIT "${ARM_CORTEX_M4_FLAGS}")
set(CMAKE_ASM_FLAGS_INIT "${ARM_CORTEX_M4_FLAGS}")
# (Compile flags are on every link line too: the linker picks the libraries
# of this multilib, thumb/v7e-m+fp/hard.)

# Programs (borg-gen, ...) run on the host; libraries, headers and packages
# come for the target only.
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE ONLY)
