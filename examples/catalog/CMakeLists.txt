# The behavior catalog of config/behaviors.config, printed, with its
# conditions evaluated over a scripted memory.
find_package(fmt REQUIRED)
add_executable(catalog main.cpp)
borg_generate(TARGET catalog CONFIG ${PROJECT_SOURCE_DIR}/config/behaviors.config NAMESPACE robot
              DOT ${CMAKE_CURRENT_BINARY_DIR}/behaviors.dot)
target_link_libraries(catalog PRIVATE fmt::fmt)
target_compile_options(catalog PRIVATE ${BORG_WARNINGS})
if(BORG_BUILD_TESTS)
  add_test(NAME example.catalog COMMAND catalog)
  set_tests_properties(example.catalog PROPERTIES LABELS examples
    PASS_REGULAR_EXPRESSION "goto_location reached the kitchen at t=3.0 s")
endif()
