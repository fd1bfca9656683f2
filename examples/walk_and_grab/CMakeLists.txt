find_package(fmt REQUIRED)
find_package(CLI11 REQUIRED)
add_executable(walk_and_grab main.cpp)
borg_generate(TARGET walk_and_grab CONFIG ${PROJECT_SOURCE_DIR}/config/behaviors.config NAMESPACE robot
              DOT ${CMAKE_CURRENT_BINARY_DIR}/behaviors.dot)
target_link_libraries(walk_and_grab PRIVATE fmt::fmt CLI11::CLI11)
target_compile_options(walk_and_grab PRIVATE ${BORG_WARNINGS})
if(BORG_BUILD_TESTS)
  add_test(NAME example.walk_and_grab COMMAND walk_and_grab --trace ${CMAKE_CURRENT_BINARY_DIR}/trace.json)
  set_tests_properties(example.walk_and_grab PROPERTIES LABELS examples
    PASS_REGULAR_EXPRESSION "done after [0-9]+ ticks .*: the robot is in the kitchen, holding the cup")
  add_test(NAME example.walk_and_grab_empty_table COMMAND walk_and_grab --empty-table)
  set_tests_properties(example.walk_and_grab_empty_table PROPERTIES LABELS examples WILL_FAIL TRUE)
  add_test(NAME example.walk_and_grab_empty_table_reason COMMAND walk_and_grab --empty-table)
  set_tests_properties(example.walk_and_grab_empty_table_reason PROPERTIES LABELS examples
    PASS_REGULAR_EXPRESSION "exception grab +m.isnow\\(emptytable == true\\).*stop +grab +\\(exception\\)")
endif()
