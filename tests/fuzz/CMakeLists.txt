# libFuzzer target for borg-gen's config loader and condition parser
# (BORG_FUZZ=ON, clang only).
#
#   CXX=clang++ cmake -S . -B build-fuzz -G Ninja -DBORG_FUZZ=ON -DBORG_BUILD_EXAMPLES=OFF
#   cmake --build build-fuzz --target fuzz_config
#   ctest --test-dir build-fuzz -L fuzz --output-on-failure
#
# The generator's sources are compiled again here with the fuzzer's coverage
# instrumentation and ASan + UBSan; the borg-gen tool itself is not changed.

if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR
    "BORG_FUZZ=ON needs clang with libFuzzer, but the C++ compiler is "
    "${CMAKE_CXX_COMPILER_ID} (${CMAKE_CXX_COMPILER}). Configure a fresh build directory with "
    "CXX=clang++ (AppleClang has no libFuzzer; use LLVM's clang), or set BORG_FUZZ=OFF.")
endif()

set(BORG_FUZZ_SECONDS 60 CACHE STRING "How long the fuzz_config test fuzzes, in seconds")
if(NOT BORG_FUZZ_SECONDS MATCHES "^[1-9][0-9]*$")
  message(FATAL_ERROR "BORG_FUZZ_SECONDS must be a positive whole number of seconds, not '${BORG_FUZZ_SECONDS}'")
endif()

set(borg_fuzz_sanitizers -fsanitize=address,undefined -fno-sanitize-recover=all)
set(borg_fuzz_flags -O1 -g -fno-omit-frame-pointer ${borg_fuzz_sanitizers})

# The generator's sources, the same list as borg_gen_core's.
get_target_property(borg_gen_dir borg_gen_core SOURCE_DIR)
get_target_property(borg_gen_sources borg_gen_core SOURCES)
set(borg_fuzz_gen_sources "")
foreach(src IN LISTS borg_gen_sources)
  if(NOT IS_ABSOLUTE "${src}")
    set(src "${borg_gen_dir}/${src}")
  endif()
  list(APPEND borg_fuzz_gen_sources "${src}")
endforeach()

add_library(borg_fuzz_gen_core STATIC ${borg_fuzz_gen_sources})
target_include_directories(borg_fuzz_gen_core PUBLIC ${borg_gen_dir}/src)
target_include_directories(borg_fuzz_gen_core SYSTEM PRIVATE ${BORG_TOMLPLUSPLUS_INCLUDE_DIR})
target_compile_features(borg_fuzz_gen_core PUBLIC cxx_std_20)
target_compile_options(borg_fuzz_gen_core PRIVATE ${BORG_WARNINGS} ${borg_fuzz_flags} -fsanitize=fuzzer-no-link)

add_executable(fuzz_config fuzz_config.cpp)
target_link_libraries(fuzz_config PRIVATE borg_fuzz_gen_core)
target_compile_options(fuzz_config PRIVATE ${BORG_WARNINGS} ${borg_fuzz_flags} -fsanitize=fuzzer)
target_link_options(fuzz_config PRIVATE -fsanitize=fuzzer,address,undefined)

# fuzz_config fuzzes a fresh copy of the seed corpus in the build directory,
# so the source tree is never written to. Any crash, leak, timeout or excess
# memory fails it; the input that did it is left in fuzz_config.work/artifacts.
# fuzz_config_seeds runs every seed (the reproducers of fixed bugs among them)
# once, in a second or so.
foreach(test fuzz_config fuzz_config_seeds)
  if(test STREQUAL "fuzz_config")
    set(seconds ${BORG_FUZZ_SECONDS})
  else()
    set(seconds 0)
  endif()
  add_test(NAME ${test}
    COMMAND ${CMAKE_COMMAND}
      -DNAME=${test}
      -DFUZZER=$<TARGET_FILE:fuzz_config>
      -DCORPUS=${CMAKE_CURRENT_SOURCE_DIR}/corpus
      -DDICT=${CMAKE_CURRENT_SOURCE_DIR}/config.dict
      -DWORK=${CMAKE_CURRENT_BINARY_DIR}/${test}.work
      -DSECONDS=${seconds}
      -P ${PROJECT_SOURCE_DIR}/tests/support/run_fuzzer.cmake)
  math(EXPR timeout "${seconds} + 300")
  set_tests_properties(${test} PROPERTIES
    LABELS fuzz
    TIMEOUT ${timeout}
    ENVIRONMENT "ASAN_OPTIONS=detect_leaks=1;UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1")
endforeach()
