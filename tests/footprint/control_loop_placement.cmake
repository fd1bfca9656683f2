# control_loop_placement: OBJECT (control_loop.cpp compiled optimized) must
# hold borg_control_loop in an ordinary text section. GCC moves a function
# to .text.unlikely, optimized for size and unaligned, when it predicts that
# the function is rarely run, e.g. because every path through it calls a
# function it found to be cold.
#   cmake -DOBJDUMP=objdump -DOBJECT=control_loop.o -P control_loop_placement.cmake
foreach(var OBJDUMP OBJECT)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "control_loop_placement: ${var} is not set")
  endif()
endforeach()
execute_process(COMMAND ${OBJDUMP} -t ${OBJECT} RESULT_VARIABLE rc OUTPUT_VARIABLE symbols ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "control_loop_placement: ${OBJDUMP} -t ${OBJECT} failed: ${err}")
endif()
string(REGEX MATCH "[^\n]*[ \t]borg_control_loop\n" line "${symbols}\n")
if(line STREQUAL "")
  message(FATAL_ERROR "control_loop_placement: no symbol borg_control_loop in ${OBJECT}")
endif()
string(REGEX MATCH "[ \t](\\.text[^ \t]*)[ \t]" section "${line}")
set(section "${CMAKE_MATCH_1}")
if(section STREQUAL "")
  message(FATAL_ERROR "control_loop_placement: borg_control_loop is not in a text section: ${line}")
endif()
if(section MATCHES "^\\.text\\.unlikely")
  message(FATAL_ERROR "control_loop_placement: the compiler put the user's control loop in ${section}, "
                      "as code that rarely runs (optimized for size): a borg entry point it calls was "
                      "taken for cold code. ${line}")
endif()
message(STATUS "control_loop_placement: borg_control_loop is in ${section}")
