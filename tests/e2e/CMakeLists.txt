# tests/e2e: the demo as a user runs it, `fetch_cup --robot tcp:127.0.0.1:PORT`
# and `--robot serial:PATH`, against a separate pioneer-sim process (on a
# free port, or serving a pseudo-terminal with --pty), with faults: the
# simulator stopped (SIGSTOP) or killed while the robot drives, corrupted
# bytes, a robot that never answers, a new simulator on the same port
# (--reconnect), a link cut mid-SIP (--cut-mid-sip). fault_cases.py (Python 3, standard library only) runs one
# case over one transport; each is one CTest test, e2e.<case>.<transport>,
# so `ctest -j2` overlaps them (most take the task's ~46 s of real time).
# Logs of both processes, timestamped as read: logs/<case>.<transport>.log here.
# Only added when the fetch_cup and pioneer-sim targets exist.
find_package(Python3 REQUIRED COMPONENTS Interpreter)

# case: transports
set(borg_e2e_cases
  complete:tcp,pty
  freeze:tcp,pty
  kill:tcp,pty
  noise:tcp,pty
  noise_in:tcp
  silent:tcp,pty
  reconnect:tcp
  cut_mid_sip:tcp)

foreach(entry IN LISTS borg_e2e_cases)
  string(REPLACE ":" ";" parts "${entry}")
  list(GET parts 0 case)
  list(GET parts 1 transports)
  string(REPLACE "," ";" transports "${transports}")
  foreach(transport IN LISTS transports)
    # The harness's own limit (it kills what it started and says why) is
    # below CTest's, which would leave the processes behind.
    set(limit 200)
    if(case MATCHES "^(freeze|kill|silent|cut_mid_sip)$")
      set(limit 60)
    endif()
    math(EXPR ctest_limit "${limit} + 30")
    add_test(NAME e2e.${case}.${transport}
      COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/fault_cases.py
              --fetch-cup $<TARGET_FILE:fetch_cup> --sim $<TARGET_FILE:pioneer-sim>
              --world ${PROJECT_SOURCE_DIR}/sim/worlds/apartment.world
              --logs ${CMAKE_CURRENT_BINARY_DIR}/logs --limit ${limit}
              ${case} ${transport})
    set_tests_properties(e2e.${case}.${transport} PROPERTIES LABELS body TIMEOUT ${ctest_limit}
      ENVIRONMENT PYTHONDONTWRITEBYTECODE=1)
  endforeach()
endforeach()
