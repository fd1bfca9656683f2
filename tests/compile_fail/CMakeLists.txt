# tests/compile_fail: mistakes in conditions written in C++ must not build,
# and must say why with borg's own static_assert message.
#
# Each <case>.cpp has its mistake under #ifdef BORG_EXPECT_FAILURE. Two
# tests per case, both only run the compiler (-fsyntax-only):
#   compile_fail.<case>          with the macro: the output must contain the
#                                message below (so a failure for another
#                                reason does not pass)
#   compile_fail.<case>.control  without it: must compile, warning-free
#
# The expected messages, one per case: a case, then the text of the
# static_assert it must report (escaped into a regex below). Keep the texts
# free of ';' and of square brackets, which CMake lists treat specially.
set(borg_compile_fail_cases
  bool_equals_string
    "borg condition: '==' and '!=' compare a number with a number, or two values of one type"
  enum_with_integer
    "borg condition: '==' and '!=' compare a number with a number, or two values of one type"
  ordering_on_bool
    "borg condition: '<', '<=', '>' and '>=' compare numbers only (int or float)"
  arithmetic_on_string
    "borg condition: '+', '-', '*' and '/' need numbers (int or float) on both sides"
  and_on_number
    "borg condition: 'and' / 'or' (&&, ||) need bool on both sides"
  not_on_number
    "borg condition: 'not' (!) needs a bool"
  negate_bool
    "borg condition: unary '-' needs a number"
  isnow_without_memory
    "borg condition: m.isnow(...) / m.wasever(...) around something that reads no memory key"
  wasever_without_memory
    "borg condition: m.isnow(...) / m.wasever(...) around something that reads no memory key"
  isnow_of_plain_value
    "borg condition: m.isnow(...) / m.wasever(...) around a plain C++ value, which reads no memory key"
  isnow_of_number
    "borg condition: m.isnow(...) and m.wasever(...) need a bool condition inside"
  nested_isnow
    "borg condition: m.isnow(...) / m.wasever(...) cannot contain another memory query"
  wasever_in_isnow
    "borg condition: m.isnow(...) / m.wasever(...) cannot contain another memory query"
  child_status_in_isnow
    "borg condition: m.isnow(...) / m.wasever(...) cannot contain a child's status"
  named_condition_not_bool
    "borg condition: a precondition, postcondition or exception must be a bool condition"
  key_named_undeclared
    "borg memory: no memory key of that name is declared"
  string_literal_too_long
    "borg::string: the literal is longer than the string's capacity"
  param_of_other_behavior
    "borg condition: 'self.<parameter>' is evaluated for a behavior whose parameter struct is not the one the parameter belongs to"
  param_env_params_by_value
    "borg condition: env.params() must return a reference to the parameter struct"
  freshness_not_finite
    "borg memory: every memory key's freshness must be a positive, finite number of seconds"
)

# Boost's headers, unless the compiler searches that directory anyway
# (`-isystem /usr/include` would break libstdc++'s #include_next).
set(borg_cf_boost_dirs "")
if(TARGET Boost::headers)
  get_target_property(borg_cf_boost_dirs Boost::headers INTERFACE_INCLUDE_DIRECTORIES)
endif()
if(NOT borg_cf_boost_dirs)
  set(borg_cf_boost_dirs ${Boost_INCLUDE_DIRS})
endif()
set(borg_cf_include_flags -I${PROJECT_SOURCE_DIR}/include)
foreach(dir IN LISTS borg_cf_boost_dirs)
  if(NOT dir IN_LIST CMAKE_CXX_IMPLICIT_INCLUDE_DIRECTORIES)
    list(APPEND borg_cf_include_flags -isystem ${dir})
  endif()
endforeach()

set(borg_cf_command ${CMAKE_CXX_COMPILER} -std=c++20 -fsyntax-only ${borg_cf_include_flags})

list(LENGTH borg_compile_fail_cases borg_cf_length)
math(EXPR borg_cf_odd "${borg_cf_length} % 2")
if(borg_cf_odd)
  message(FATAL_ERROR "tests/compile_fail: borg_compile_fail_cases must be pairs of a case and its message")
endif()

set(borg_cf_registered "")
while(borg_compile_fail_cases)
  list(POP_FRONT borg_compile_fail_cases case message)
  set(source ${CMAKE_CURRENT_SOURCE_DIR}/${case}.cpp)
  if(NOT EXISTS ${source})
    message(FATAL_ERROR "tests/compile_fail: no ${case}.cpp for the case '${case}'")
  endif()
  list(APPEND borg_cf_registered ${source})
  # The message as a regular expression that matches exactly that text.
  string(REGEX REPLACE "([][.*+?^$()|\\\\])" "\\\\\\1" regex "${message}")

  add_test(NAME compile_fail.${case}
    COMMAND ${borg_cf_command} -DBORG_EXPECT_FAILURE ${source})
  set_tests_properties(compile_fail.${case} PROPERTIES
    LABELS compile-fail
    PASS_REGULAR_EXPRESSION "${regex}")

  add_test(NAME compile_fail.${case}.control
    COMMAND ${borg_cf_command} ${BORG_WARNINGS} ${source})
  set_tests_properties(compile_fail.${case}.control PROPERTIES LABELS compile-fail)
endwhile()

# Every case file is registered.
file(GLOB borg_cf_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(source IN LISTS borg_cf_sources)
  if(NOT source IN_LIST borg_cf_registered)
    message(FATAL_ERROR "tests/compile_fail: ${source} has no entry in borg_compile_fail_cases")
  endif()
endforeach()
