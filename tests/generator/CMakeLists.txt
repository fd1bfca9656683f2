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
