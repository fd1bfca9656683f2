# tests/body_client: the Pioneer client of include/borg/body (transports,
# the ARCOS connection, the body controller and its command merging, the
# robot state in memory, an executive driving the robot) against the
# simulated Pioneer of include/borg/sim: in-process on simulated time, over
# loopback TCP and over a pseudo-terminal in real time. Every wait is
# bounded. behaviors.config holds two behaviors and is generated with the
# Pioneer's memory fragment, config/pioneer.config, as namespace bc.
find_package(Threads REQUIRED)

borg_add_doctest(test_body_client
  SOURCES
    test_connection.cpp
    test_commands.cpp
    test_actions.cpp
    test_confirmation.cpp
    test_memory.cpp
    test_sonar_memory.cpp
    test_executive.cpp
    test_hostile_server.cpp
    test_next_due.cpp
  LABELS body
  LIBRARIES Threads::Threads)
borg_generate(TARGET test_body_client CONFIG behaviors.config ${BORG_PIONEER_CONFIG} NAMESPACE bc)
target_include_directories(test_body_client PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(test_body_client PROPERTIES TIMEOUT 120)

# Real time: loopback TCP and a pseudo-terminal (a few seconds each).
borg_add_doctest(test_body_client_io
  SOURCES
    test_tcp.cpp
    test_tcp_executive.cpp
    test_reconnect.cpp
    test_serial.cpp
  LABELS body
  LIBRARIES Threads::Threads)
borg_generate(TARGET test_body_client_io CONFIG behaviors.config ${BORG_PIONEER_CONFIG} NAMESPACE bc)
target_include_directories(test_body_client_io PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(test_body_client_io PROPERTIES TIMEOUT 120)

# The client headers without exceptions or RTTI, running a short session.
add_executable(test_body_client_no_exceptions no_exceptions.cpp)
target_link_libraries(test_body_client_no_exceptions PRIVATE borg::borg)
target_compile_options(test_body_client_no_exceptions PRIVATE ${BORG_WARNINGS} -fno-exceptions -fno-rtti)
add_test(NAME test_body_client_no_exceptions COMMAND test_body_client_no_exceptions)
set_tests_properties(test_body_client_no_exceptions PROPERTIES LABELS body TIMEOUT 30)

# Two Pioneers from one executive, each writing its state under its own key
# prefix (robot_keys<"left.", "right.">; the config with two prefixed copies
# of config/pioneer.config, borg_pioneer_config): in-process on one simulated
# clock, and against two pioneer-sim processes over TCP (when pioneer-sim is
# built; the test starts both on free ports and kills both on every path).
borg_pioneer_config(left. BORG_TEST_LEFT_CONFIG)
borg_pioneer_config(right. BORG_TEST_RIGHT_CONFIG)
borg_add_doctest(test_two_robots SOURCES test_two_robots.cpp LABELS body)
borg_generate(TARGET test_two_robots CONFIG two_robots.config ${BORG_TEST_LEFT_CONFIG} ${BORG_TEST_RIGHT_CONFIG}
              NAMESPACE two)
target_include_directories(test_two_robots PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(test_two_robots PROPERTIES TIMEOUT 60)
if(TARGET pioneer-sim)
  borg_add_doctest(test_two_robots_tcp SOURCES test_two_robots_tcp.cpp LABELS body)
  borg_generate(TARGET test_two_robots_tcp CONFIG two_robots.config ${BORG_TEST_LEFT_CONFIG} ${BORG_TEST_RIGHT_CONFIG}
                NAMESPACE two)
  target_include_directories(test_two_robots_tcp PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(test_two_robots_tcp PRIVATE "BORG_TEST_PIONEER_SIM=\"$<TARGET_FILE:pioneer-sim>\"")
  add_dependencies(test_two_robots_tcp pioneer-sim)
  set_tests_properties(test_two_robots_tcp PROPERTIES TIMEOUT 60)
endif()

# borg_pioneer_config's refusals, each saying what is wrong: a prefix that is
# not names each followed by '.', a fragment line it cannot prefix, no fragment.
# (CMake wraps the messages: the expected texts skip the line breaks.)
foreach(case IN ITEMS "bad_prefix|left|${BORG_PIONEER_CONFIG}|the key prefix 'left' is not one or more.*followed by '\\.'"
                      "unquoted_key|left.|${CMAKE_CURRENT_SOURCE_DIR}/pioneer_config_unquoted.config|pioneer_config_unquoted.config: a line.*quoted key.*'robot\\.y"
                      "no_fragment|left.|${CMAKE_CURRENT_SOURCE_DIR}/no_such.config|BORG_PIONEER_CONFIG, the Pioneer's.*no_such\\.config")
  string(REPLACE "|" ";" parts "${case}")
  list(GET parts 0 name)
  list(GET parts 1 prefix)
  list(GET parts 2 fragment)
  list(GET parts 3 expected)
  add_test(NAME body.pioneer_config.${name}
    COMMAND ${CMAKE_COMMAND} -DPREFIX=${prefix} -DFRAGMENT=${fragment} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/pioneer_config_${name}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/pioneer_config_case.cmake)
  set_tests_properties(body.pioneer_config.${name} PROPERTIES LABELS body PASS_REGULAR_EXPRESSION "${expected}")
endforeach()
