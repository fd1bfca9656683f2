cmake_minimum_required(VERSION 3.25)
project(borg VERSION 0.1.0 DESCRIPTION "Compile-time behavior graphs for robots" LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)

option(BORG_BUILD_TESTS "Build the tests" ${PROJECT_IS_TOP_LEVEL})
option(BORG_BUILD_EXAMPLES "Build the examples" ${PROJECT_IS_TOP_LEVEL})
option(BORG_BUILD_BENCHMARKS "Build the benchmarks" ${PROJECT_IS_TOP_LEVEL})
option(BORG_WERROR "Treat warnings as errors" ${PROJECT_IS_TOP_LEVEL})
option(BORG_FUZZ "Build the libFuzzer targets (clang only)" OFF)
option(BORG_BUILD_SIM "Build pioneer-sim, the simulated Pioneer 3-DX" ON)
set(BORG_SANITIZE "" CACHE STRING "Sanitizers for every target, e.g. address,undefined")

include(GNUInstallDirs)

if(BORG_SANITIZE)
  add_compile_options(-fsanitize=${BORG_SANITIZE} -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=${BORG_SANITIZE})
endif()

# Warnings for the project's own targets.
set(BORG_WARNINGS -Wall -Wextra -Wpedantic)
if(BORG_WERROR)
  list(APPEND BORG_WARNINGS -Werror)
endif()

find_package(Boost 1.81 REQUIRED)

# ---------------------------------------------------------------- the library
add_library(borg INTERFACE)
add_library(borg::borg ALIAS borg)
target_include_directories(borg INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(borg INTERFACE Boost::headers)
target_compile_features(borg INTERFACE cxx_std_20)

# ---------------------------------------------------------------- borg-gen
add_subdirectory(generator)

include(cmake/borg_generate.cmake)

# The [memory] fragment the Pioneer body writes (robot.x, robot.stalled, ...):
# borg_generate(TARGET t CONFIG behaviors.config ${BORG_PIONEER_CONFIG}).
set(BORG_PIONEER_CONFIG ${CMAKE_CURRENT_SOURCE_DIR}/config/pioneer.config)

# ---------------------------------------------------------------- the rest
if(BORG_BUILD_TESTS)
  enable_testing()  # before the examples and benchmarks: they register tests too
endif()
if(BORG_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()
if(BORG_BUILD_SIM)
  add_subdirectory(sim)
endif()
if(BORG_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(BORG_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()

# ---------------------------------------------------------------- install
include(CMakePackageConfigHelpers)
install(DIRECTORY include/borg DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(FILES config/pioneer.config DESTINATION ${CMAKE_INSTALL_DATADIR}/borg OPTIONAL)
install(TARGETS borg borg-gen EXPORT borgTargets
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(EXPORT borgTargets NAMESPACE borg:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/borg)
configure_package_config_file(cmake/borgConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/borgConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/borg
  PATH_VARS CMAKE_INSTALL_DATADIR)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/borgConfigVersion.cmake
  COMPATIBILITY SameMinorVersion ARCH_INDEPENDENT)
install(FILES
  ${CMAKE_CURRENT_BINARY_DIR}/borgConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/borgConfigVersion.cmake
  cmake/borg_generate.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/borg)
