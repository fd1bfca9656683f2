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
    test_memory.cpp
    test_sonar_memory.cpp
    test_executive.cpp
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
