# tests/body: the ARCOS protocol layer (include/borg/body/arcos): framing and
# checksum, the stream decoder, client commands, SIP decoding and encoding,
# odometry, the handshake's packets and the robot parameters.

borg_add_doctest(test_body_arcos
  SOURCES
    test_packet.cpp
    test_decoder.cpp
    test_commands.cpp
    test_sip.cpp
    test_handshake.cpp
    test_built_in_place.cpp
  LABELS body)
# Bounds-checked std::array and std::span in the tests.
target_compile_definitions(test_body_arcos PRIVATE _GLIBCXX_ASSERTIONS)

# Builds for firmware-like targets (no exceptions, no RTTI) and, outside the
# sanitizer builds, allocates nothing over a session of packets.
add_executable(test_body_arcos_no_exceptions no_exceptions.cpp)
target_link_libraries(test_body_arcos_no_exceptions PRIVATE borg::borg)
target_compile_options(test_body_arcos_no_exceptions PRIVATE ${BORG_WARNINGS} -fno-exceptions -fno-rtti)
borg_count_allocations(test_body_arcos_no_exceptions)
add_test(NAME test_body_arcos_no_exceptions COMMAND test_body_arcos_no_exceptions)
set_tests_properties(test_body_arcos_no_exceptions PROPERTIES LABELS body)
