# The main demo: fetch the cup on the simulated Pioneer (in-process, on
# simulated time) or on a real one.
find_package(fmt REQUIRED)
find_package(CLI11 REQUIRED)
add_executable(fetch_cup main.cpp)
borg_generate(TARGET fetch_cup CONFIG behaviors.config ${BORG_PIONEER_CONFIG} NAMESPACE fetch
              DOT ${CMAKE_CURRENT_BINARY_DIR}/fetch_cup.dot)
target_compile_definitions(fetch_cup PRIVATE
  FETCH_CUP_WORLD="${PROJECT_SOURCE_DIR}/sim/worlds/apartment.world"
  FETCH_CUP_DOT="${CMAKE_CURRENT_BINARY_DIR}/fetch_cup.dot")
target_link_libraries(fetch_cup PRIVATE fmt::fmt CLI11::CLI11)
target_compile_options(fetch_cup PRIVATE ${BORG_WARNINGS})
if(BORG_BUILD_TESTS)
  add_test(NAME example.fetch_cup COMMAND fetch_cup --seed 1 --trace ${CMAKE_CURRENT_BINARY_DIR}/fetch_cup_trace.json
                                          --dot ${CMAKE_CURRENT_BINARY_DIR}/fetch_cup_copy.dot)
  set_tests_properties(example.fetch_cup PROPERTIES LABELS examples TIMEOUT 60
    PASS_REGULAR_EXPRESSION "DONE after [0-9]+ ticks.*the cup is at .* from the kitchen")
  add_test(NAME example.fetch_cup_exit_status COMMAND fetch_cup --seed 1)
  set_tests_properties(example.fetch_cup_exit_status PROPERTIES LABELS examples TIMEOUT 60)
  add_test(NAME example.fetch_cup_empty_table COMMAND fetch_cup --empty-table)
  set_tests_properties(example.fetch_cup_empty_table PROPERTIES LABELS examples TIMEOUT 60 WILL_FAIL TRUE)
  add_test(NAME example.fetch_cup_empty_table_reason COMMAND fetch_cup --empty-table)
  set_tests_properties(example.fetch_cup_empty_table_reason PROPERTIES LABELS examples TIMEOUT 60
    PASS_REGULAR_EXPRESSION "exception grab +m.isnow\\(emptytable == true\\).*stop +grab +\\(exception\\).*FAILED")
  add_test(NAME example.fetch_cup_follow_me COMMAND fetch_cup --task follow_me --duration 3)
  set_tests_properties(example.fetch_cup_follow_me PROPERTIES LABELS examples TIMEOUT 60
    PASS_REGULAR_EXPRESSION "follow_me for [0-9.]+ s simulated.*moved forward")
  add_test(NAME example.fetch_cup_timeout COMMAND fetch_cup --timeout-case)
  set_tests_properties(example.fetch_cup_timeout PROPERTIES LABELS examples TIMEOUT 60
    PASS_REGULAR_EXPRESSION "failure +to_table +timeout.*FAILED")
  add_test(NAME example.fetch_cup_learning
    COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:fetch_cup> -P ${CMAKE_CURRENT_SOURCE_DIR}/check_learning.cmake)
  set_tests_properties(example.fetch_cup_learning PROPERTIES LABELS examples TIMEOUT 300)
endif()
