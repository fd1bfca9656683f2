# One compile-fail case, run by CTest (see harness.cmake):
#   cmake -DCOMPILER=<c++> -DFLAGS=<flags, ';'-separated> -DSOURCE=<case.cpp> -DMODE=fail|control -P run_case.cmake
#
# The case file says what it must report, one line per message:
#   // expect: borg implementation: update exists but cannot be called ...
# The text is matched literally, and only on a line of the compiler's output
# that reports an error (so that a source line the compiler echoes does not
# count).
#   MODE=fail     compiled with -DBORG_EXPECT_FAILURE: must fail, report each
#                 expected message, and report no more errors than it expects
#                 (one message per mistake, not a cascade; a case whose
#                 message is followed by others says how many errors there
#                 are in all: `// errors: 2`)
#   MODE=control  compiled without it (and with the project's warnings): must
#                 compile, warning-free
cmake_minimum_required(VERSION 3.25)

foreach(var COMPILER SOURCE MODE)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "run_case.cmake: ${var} is not set")
  endif()
endforeach()

file(READ "${SOURCE}" text)
set(expects "")
set(expect_count 0)
set(rest "\n${text}")
while(TRUE)
  string(FIND "${rest}" "\n// expect: " at)
  if(at EQUAL -1)
    break()
  endif()
  math(EXPR start "${at} + 12")
  string(SUBSTRING "${rest}" ${start} -1 rest)
  string(FIND "${rest}" "\n" end)
  string(SUBSTRING "${rest}" 0 ${end} message)
  string(STRIP "${message}" message)
  if(message STREQUAL "")
    message(FATAL_ERROR "${SOURCE}: an empty '// expect:' line")
  endif()
  math(EXPR expect_count "${expect_count} + 1")
  set(expect_${expect_count} "${message}")
endwhile()
if(expect_count EQUAL 0)
  message(FATAL_ERROR "${SOURCE}: no '// expect: <message>' line; each case says what it must report")
endif()

if(MODE STREQUAL "fail")
  set(extra -DBORG_EXPECT_FAILURE)
elseif(MODE STREQUAL "control")
  set(extra "")
else()
  message(FATAL_ERROR "run_case.cmake: MODE must be fail or control, not '${MODE}'")
endif()

execute_process(COMMAND ${COMPILER} ${FLAGS} ${extra} "${SOURCE}"
  RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
set(output "${out}${err}")

if(MODE STREQUAL "control")
  if(NOT status EQUAL 0 OR NOT output STREQUAL "")
    message(FATAL_ERROR "${SOURCE}: the control (without BORG_EXPECT_FAILURE) must compile warning-free; "
                        "status ${status}, output:\n${output}")
  endif()
  message(STATUS "${SOURCE}: the control compiles")
  return()
endif()

if(status EQUAL 0)
  message(FATAL_ERROR "${SOURCE}: compiled with BORG_EXPECT_FAILURE, but must not:\n${output}")
endif()

# Each expected message, on a line that reports an error.
foreach(i RANGE 1 ${expect_count})
  set(message "${expect_${i}}")
  string(LENGTH "${message}" message_length)
  set(found FALSE)
  set(search "${output}")
  while(NOT found)
    string(FIND "${search}" "${message}" at)
    if(at EQUAL -1)
      break()
    endif()
    string(SUBSTRING "${search}" 0 ${at} before)
    string(FIND "${before}" "\n" line_start REVERSE)
    math(EXPR line_start "${line_start} + 1")
    string(SUBSTRING "${before}" ${line_start} -1 line_head)
    if(line_head MATCHES "error")
      set(found TRUE)
    else()
      math(EXPR next "${at} + ${message_length}")
      string(SUBSTRING "${search}" ${next} -1 search)
    endif()
  endwhile()
  if(NOT found)
    message(FATAL_ERROR "${SOURCE}: the compiler did not report\n  ${message}\nas an error; its output:\n${output}")
  endif()
endforeach()

# No cascade: as many errors as messages expected, unless the case says
# how many more follow (`// errors: N`, the errors in all, for a mistake
# whose message is followed by others).
set(error_limit ${expect_count})
string(REGEX MATCH "\n// errors: ([0-9]+)" declared "\n${text}")
if(declared)
  set(error_limit ${CMAKE_MATCH_1})
endif()
# The same for one compiler (`// clang errors: N`): clang takes a class
# whose static_assert failed for incomplete, so reading its value where the
# message is raised is one more error there.
if(COMPILER_ID STREQUAL "Clang" OR COMPILER MATCHES "clang")
  string(REGEX MATCH "\n// clang errors: ([0-9]+)" declared "\n${text}")
  if(declared)
    set(error_limit ${CMAKE_MATCH_1})
  endif()
endif()
string(REGEX MATCHALL "(^|\n)[^\n]*: error: " errors "${output}")
list(LENGTH errors error_count)
if(NOT error_count EQUAL error_limit)
  message(FATAL_ERROR "${SOURCE}: ${error_count} errors reported, ${error_limit} expected; its output:\n${output}")
endif()
message(STATUS "${SOURCE}: fails with the expected message")
