# libFuzzer target for the ARCOS protocol layer's stream decoder and packet
# readers (BORG_FUZZ=ON, clang only).
#
#   CXX=clang++ cmake -S . -B build-fuzz -G Ninja -DBORG_FUZZ=ON -DBORG_BUILD_EXAMPLES=OFF
#   cmake --build build-fuzz --target fuzz_arcos_decoder
#   ctest --test-dir build-fuzz -R fuzz_arcos_decoder --output-on-failure
#
# The headers are compiled here with the fuzzer's coverage instrumentation
# and ASan + UBSan.

if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR
    "BORG_FUZZ=ON needs clang with libFuzzer, but the C++ compiler is "
    "${CMAKE_CXX_COMPILER_ID} (${CMAKE_CXX_COMPILER}). Configure a fresh build directory with "
    "CXX=clang++, or set BORG_FUZZ=OFF.")
endif()

set(BORG_FUZZ_SECONDS 60 CACHE STRING "How long each fuzz test fuzzes, in seconds")
if(NOT BORG_FUZZ_SECONDS MATCHES "^[1-9][0-9]*$")
  message(FATAL_ERROR "BORG_FUZZ_SECONDS must be a positive whole number of seconds, not '${BORG_FUZZ_SECONDS}'")
endif()

add_executable(fuzz_arcos_decoder fuzz_arcos_decoder.cpp)
target_link_libraries(fuzz_arcos_decoder PRIVATE borg::borg)
target_compile_options(fuzz_arcos_decoder PRIVATE ${BORG_WARNINGS}
  -O1 -g -fno-omit-frame-pointer -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all)
target_link_options(fuzz_arcos_decoder PRIVATE -fsanitize=fuzzer,address,undefined)

# The test fuzzes a fresh copy of the seed corpus in the build directory, so
# the source tree is never written to. Any crash, failed invariant, leak,
# timeout or excess memory fails it; the input that did it is left in
# fuzz_arcos_decoder.work/artifacts.
add_test(NAME fuzz_arcos_decoder
  COMMAND ${CMAKE_COMMAND}
    -DNAME=fuzz_arcos_decoder
    -DFUZZER=$<TARGET_FILE:fuzz_arcos_decoder>
    -DCORPUS=${CMAKE_CURRENT_SOURCE_DIR}/corpus
    -DDICT=${CMAKE_CURRENT_SOURCE_DIR}/arcos.dict
    -DWORK=${CMAKE_CURRENT_BINARY_DIR}/fuzz_arcos_decoder.work
    -DSECONDS=${BORG_FUZZ_SECONDS}
    -P ${PROJECT_SOURCE_DIR}/tests/support/run_fuzzer.cmake)
# `ctest -L fuzz` builds the fuzzer first if nobody did (a fixture), so a
# run that built only some fuzz targets still finds this one.
add_test(NAME fuzz_arcos_decoder_build
  COMMAND ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR} --target fuzz_arcos_decoder)
set_tests_properties(fuzz_arcos_decoder_build PROPERTIES
  LABELS fuzz
  FIXTURES_SETUP fuzz_arcos_decoder_binary)
math(EXPR borg_fuzz_body_timeout "${BORG_FUZZ_SECONDS} + 300")
set_tests_properties(fuzz_arcos_decoder PROPERTIES
  LABELS fuzz
  FIXTURES_REQUIRED fuzz_arcos_decoder_binary
  TIMEOUT ${borg_fuzz_body_timeout}
  ENVIRONMENT "ASAN_OPTIONS=detect_leaks=1;UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1")
