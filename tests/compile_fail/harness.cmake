# The one harness of the compile-fail tests (label compile-fail).
#
#   borg_add_compile_fail_cases(<prefix> [INCLUDES <dirs...>] [NOT_CASES <files...>])
#
# registers every *.cpp of the calling directory but NOT_CASES as a case: its mistake is
# under #ifdef BORG_EXPECT_FAILURE, and it carries the messages it must
# report as `// expect: <text>` lines next to it (run_case.cmake says how
# they are matched). Two tests per case, both only run the compiler
# (-fsyntax-only):
#   <prefix>.<case>          with the macro: fails with exactly those messages
#   <prefix>.<case>.control  without it: compiles warning-free (BORG_WARNINGS)
set(BORG_COMPILE_FAIL_RUNNER ${CMAKE_CURRENT_LIST_DIR}/run_case.cmake)

function(borg_add_compile_fail_cases prefix)
  cmake_parse_arguments(PARSE_ARGV 1 ARG "" "" "INCLUDES;NOT_CASES")
  set(flags -std=c++20 -fsyntax-only -I${PROJECT_SOURCE_DIR}/include)
  foreach(dir IN LISTS ARG_INCLUDES)
    list(APPEND flags -I${dir})
  endforeach()
  list(APPEND flags ${BORG_TEST_BOOST_FLAGS})  # tests/CMakeLists.txt
  string(REPLACE ";" "\\;" fail_flags "${flags}")
  string(REPLACE ";" "\\;" control_flags "${flags};${BORG_WARNINGS}")

  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
  set(count 0)
  foreach(source IN LISTS sources)
    get_filename_component(case ${source} NAME_WE)
    get_filename_component(file ${source} NAME)
    if(file IN_LIST ARG_NOT_CASES)
      continue()
    endif()
    file(STRINGS ${source} expects REGEX "^// expect: ")
    if(NOT expects)
      message(FATAL_ERROR "${source}: a compile-fail case without a '// expect: <message>' line")
    endif()
    math(EXPR count "${count} + 1")
    add_test(NAME ${prefix}.${case}
      COMMAND ${CMAKE_COMMAND} -DCOMPILER=${CMAKE_CXX_COMPILER} -DCOMPILER_ID=${CMAKE_CXX_COMPILER_ID} -DFLAGS=${fail_flags} -DSOURCE=${source}
              -DMODE=fail -P ${BORG_COMPILE_FAIL_RUNNER})
    add_test(NAME ${prefix}.${case}.control
      COMMAND ${CMAKE_COMMAND} -DCOMPILER=${CMAKE_CXX_COMPILER} -DFLAGS=${control_flags} -DSOURCE=${source}
              -DMODE=control -P ${BORG_COMPILE_FAIL_RUNNER})
    set_tests_properties(${prefix}.${case} ${prefix}.${case}.control PROPERTIES LABELS compile-fail)
  endforeach()
  if(count EQUAL 0)
    message(FATAL_ERROR "${CMAKE_CURRENT_SOURCE_DIR}: no compile-fail case (a .cpp with a '// expect:' line)")
  endif()
endfunction()
