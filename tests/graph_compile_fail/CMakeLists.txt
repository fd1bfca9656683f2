# Build errors of a behavior graph that cannot run: each case must fail to
# compile with borg's message, and compile without its mistake (the control).

# The generated header the cases include.
add_library(graph_compile_fail_header OBJECT header.cpp)
borg_generate(TARGET graph_compile_fail_header CONFIG behaviors.config NAMESPACE gcf)
set(generated ${CMAKE_CURRENT_BINARY_DIR}/borg_generated/graph_compile_fail_header)

set(flags -std=c++20 -fsyntax-only -I${PROJECT_SOURCE_DIR}/include -I${generated} -I${CMAKE_CURRENT_SOURCE_DIR})
get_target_property(boost_include Boost::headers INTERFACE_INCLUDE_DIRECTORIES)
if(NOT boost_include STREQUAL "/usr/include")  # -isystem /usr/include would hide the C library's headers
  list(APPEND flags -isystem ${boost_include})
endif()

set(cases
  "missing_implementation|borg graph: an implementation listed in behaviors\\.config has no C\\+\\+ type"
  "contains_itself|borg graph: a behavior contains itself"
  "precondition_missing_child|borg graph: a condition names a child that this implementation does not have"
  "postcondition_missing_child|borg graph: a condition names a child that this implementation does not have"
  "memory_wrong_type|borg memory: the value written has the wrong type for this key"
  "timeout_not_positive|borg: a behavior's timeout must be a positive number of seconds, or borg::no_timeout")
foreach(entry IN LISTS cases)
  string(REPLACE "|" ";" parts "${entry}")
  list(GET parts 0 case)
  list(GET parts 1 regex)
  set(source ${CMAKE_CURRENT_SOURCE_DIR}/${case}.cpp)
  add_test(NAME graph_compile_fail.${case} COMMAND ${CMAKE_CXX_COMPILER} ${flags} -DBORG_EXPECT_FAILURE ${source})
  set_tests_properties(graph_compile_fail.${case} PROPERTIES LABELS compile-fail PASS_REGULAR_EXPRESSION "${regex}")
  add_test(NAME graph_compile_fail.${case}.control COMMAND ${CMAKE_CXX_COMPILER} ${flags} ${BORG_WARNINGS} ${source})
  set_tests_properties(graph_compile_fail.${case}.control PROPERTIES LABELS compile-fail)
endforeach()
