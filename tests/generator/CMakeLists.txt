# borg-gen: golden output, the generated header in use, the command line.

# The generated header of config/behaviors.config, compiled and used.
borg_add_doctest(test_generated_header SOURCES test_generated_header.cpp LABELS generator)
borg_generate(TARGET test_generated_header CONFIG ${PROJECT_SOURCE_DIR}/config/behaviors.config
              NAMESPACE robot DOT ${CMAKE_CURRENT_BINARY_DIR}/behaviors.dot)

# Golden files: borg-gen's output must not change by accident. After an
# intended change, regenerate them with scripts/update-golden.
foreach(golden behaviors literals)
  if(golden STREQUAL "behaviors")
    set(config ${PROJECT_SOURCE_DIR}/config/behaviors.config)
  else()
    set(config ${CMAKE_CURRENT_SOURCE_DIR}/golden/${golden}.config)
  endif()
  add_test(NAME golden.${golden}
    COMMAND ${CMAKE_COMMAND}
      -DBORG_GEN=$<TARGET_FILE:borg-gen> -DCONFIG=${config}
      -DEXPECTED_HEADER=${CMAKE_CURRENT_SOURCE_DIR}/golden/${golden}.hpp
      -DEXPECTED_DOT=${CMAKE_CURRENT_SOURCE_DIR}/golden/${golden}.dot
      -DWORK=${CMAKE_CURRENT_BINARY_DIR}/golden.${golden}
      -P ${CMAKE_CURRENT_SOURCE_DIR}/golden.cmake)
  set_tests_properties(golden.${golden} PROPERTIES LABELS generator)
endforeach()

# The golden header of the literal forms compiles on its own too.
add_executable(test_golden_literals_compiles golden_literals_compiles.cpp)
target_include_directories(test_golden_literals_compiles PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/golden)
target_link_libraries(test_golden_literals_compiles PRIVATE borg::borg)
target_compile_options(test_golden_literals_compiles PRIVATE ${BORG_WARNINGS})
add_test(NAME golden.literals_compiles COMMAND test_golden_literals_compiles)
set_tests_properties(golden.literals_compiles PROPERTIES LABELS generator)

# The command line: exit status, nothing written on errors, old output kept.
add_test(NAME borg_gen_cli
  COMMAND ${CMAKE_COMMAND}
    -DBORG_GEN=$<TARGET_FILE:borg-gen>
    -DSOURCE=${PROJECT_SOURCE_DIR}
    -DWORK=${CMAKE_CURRENT_BINARY_DIR}/cli
    -P ${CMAKE_CURRENT_SOURCE_DIR}/cli.cmake)
set_tests_properties(borg_gen_cli PROPERTIES LABELS generator)

# Names that look dangerous but are allowed (next to macros, keywords,
# std/boost/borg, the header's own names) and descriptions with every awkward
# character: the header compiles warning-free with g++ and clang, in strict
# and GNU modes, after the headers that define those macros, and runs.
find_program(BORG_TEST_GXX NAMES g++ REQUIRED)
find_program(BORG_TEST_CLANGXX NAMES clang++ REQUIRED)
add_test(NAME generator.hostile_names
  COMMAND ${CMAKE_COMMAND}
    -DBORG_GEN=$<TARGET_FILE:borg-gen>
    -DCONFIG=${CMAKE_CURRENT_SOURCE_DIR}/hostile_names.config
    -DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/hostile_names.cpp
    -DINCLUDE=${PROJECT_SOURCE_DIR}/include
    "-DCOMPILERS=${BORG_TEST_GXX}|${BORG_TEST_CLANGXX}"
    "-DSTDS=c++20|gnu++20"
    -DWORK=${CMAKE_CURRENT_BINARY_DIR}/hostile_names
    -P ${CMAKE_CURRENT_SOURCE_DIR}/hostile_names.cmake)
set_tests_properties(generator.hostile_names PROPERTIES LABELS "generator;both-compilers")

# borg-gen's list of macros (generator/src/macro_names.inc) holds every macro
# the compiler of this build defines with the standard library and borg's
# headers, in each -std mode: a new header or compiler cannot reopen the hole.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME generator.macro_names
  COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/update-macro-names --check
    --compiler ${CMAKE_CXX_COMPILER} --std c++20 --std c++23 --std gnu++20 --std gnu++23)
set_tests_properties(generator.macro_names PROPERTIES LABELS generator)
# ... and the check fails, naming the macro, when one is missing.
add_test(NAME generator.macro_names_missing
  COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/update-macro-names --check
    --compiler ${CMAKE_CXX_COMPILER} --std gnu++20 --without EOF --without linux)
set_tests_properties(generator.macro_names_missing PROPERTIES LABELS generator
  PASS_REGULAR_EXPRESSION "2 macros of [^\n]* are missing from generator/src/macro_names.inc[^\n]*\n  EOF \\(standard_library\\)\n  linux \\(gnu_mode\\)\n")
