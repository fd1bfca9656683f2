# fetch_cup --episodes 20: the better goto_location implementation (through
# the doors) ends up chosen more often than the direct one.
#   cmake -DEXE=path/to/fetch_cup -P check_learning.cmake
execute_process(COMMAND ${EXE} --episodes 20 --seed 1 OUTPUT_VARIABLE out RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "fetch_cup --episodes 20 exited with ${rc}:\n${out}")
endif()
if(NOT out MATCHES "goto_location chosen: goto_location_direct=([0-9]+) goto_location_waypoints=([0-9]+)")
  message(FATAL_ERROR "no 'goto_location chosen:' line in the output:\n${out}")
endif()
set(direct ${CMAKE_MATCH_1})
set(waypoints ${CMAKE_MATCH_2})
message(STATUS "goto_location_direct ${direct}, goto_location_waypoints ${waypoints}")
if(NOT waypoints GREATER direct)
  message(FATAL_ERROR "goto_location_waypoints (${waypoints}) was not chosen more often than goto_location_direct (${direct})")
endif()
