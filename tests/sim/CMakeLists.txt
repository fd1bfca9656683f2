# tests/sim: the simulated Pioneer 3-DX of include/borg/sim and the
# pioneer-sim program: world files, kinematics, walls, sonar, gripper, the
# ARCOS server byte by byte on simulated time, the in-process link, and
# the TCP server over loopback in real time (bounded by timeouts).
find_package(Threads REQUIRED)

borg_add_doctest(test_sim
  SOURCES
    test_world.cpp
    test_kinematics.cpp
    test_sensors.cpp
    test_server.cpp
    test_link.cpp
    test_aria_parity.cpp
    test_faults.cpp
  LABELS body
  LIBRARIES Threads::Threads)
target_compile_definitions(test_sim PRIVATE BORG_SIM_WORLDS_DIR="${PROJECT_SOURCE_DIR}/sim/worlds"
  _GLIBCXX_ASSERTIONS)  # bounds-checked std::array and std::span
set_tests_properties(test_sim PROPERTIES TIMEOUT 120)

# The core builds for firmware-like targets (no exceptions, no RTTI) and,
# outside the sanitizer builds, allocates nothing over whole sessions.
add_executable(test_sim_no_exceptions no_exceptions.cpp)
target_link_libraries(test_sim_no_exceptions PRIVATE borg::borg)
target_compile_options(test_sim_no_exceptions PRIVATE ${BORG_WARNINGS} -fno-exceptions -fno-rtti)
borg_count_allocations(test_sim_no_exceptions)
add_test(NAME test_sim_no_exceptions COMMAND test_sim_no_exceptions)
set_tests_properties(test_sim_no_exceptions PROPERTIES LABELS body)

borg_add_doctest(test_sim_tcp SOURCES test_tcp.cpp LABELS body LIBRARIES Threads::Threads)
set_tests_properties(test_sim_tcp PROPERTIES TIMEOUT 60)

# The server under abuse (silent, slow, idle and non-reading clients, a
# flood, a frozen clock, line noise) and over a pseudo-terminal, in real
# time: about 25 s in all, each wait bounded.
borg_add_doctest(test_sim_abuse SOURCES test_abuse.cpp test_pty.cpp LABELS body LIBRARIES Threads::Threads)
set_tests_properties(test_sim_abuse PROPERTIES TIMEOUT 90)

# The program: bad arguments are refused with a clear message; a good run
# listens, and SIGINT stops it cleanly.
if(TARGET pioneer-sim)
  function(borg_sim_cli_test name regex)
    add_test(NAME sim.cli.${name} COMMAND pioneer-sim ${ARGN})
    set_tests_properties(sim.cli.${name} PROPERTIES LABELS body TIMEOUT 20 PASS_REGULAR_EXPRESSION "${regex}")
  endfunction()
  borg_sim_cli_test(port_range "--port: 70000 is not in the range 0 to 65535" --port 70000)
  borg_sim_cli_test(port_word "--port: 'http' is not a whole number" --port http)
  borg_sim_cli_test(bind "not a numeric IPv4 or IPv6 address" --bind example.org)
  borg_sim_cli_test(cycle "--cycle-ms: 5 is not in the range 10 to 255" --cycle-ms 5)
  borg_sim_cli_test(seed "Could not convert: --seed = abc" --seed abc)
  borg_sim_cli_test(world_missing "--world: File does not exist: no-such.world" --world no-such.world)
  borg_sim_cli_test(world_broken "broken.world:4: 'wall' takes 4 numbers"
    --world ${CMAKE_CURRENT_SOURCE_DIR}/worlds/broken.world)
  borg_sim_cli_test(extra "The following argument was not expected: extra" extra)
  borg_sim_cli_test(help "--cycle-ms" --help)
  borg_sim_cli_test(help_options
    "--pty.*--handshake-timeout.*--idle-timeout.*--output-timeout.*--noise.*--noise-in.*--noise-seed.*--log-commands.*--log-sips"
    --help)
  borg_sim_cli_test(handshake_timeout_word "--handshake-timeout: 'soon' is not a number" --handshake-timeout soon)
  borg_sim_cli_test(handshake_timeout_range "--handshake-timeout: -1 is not in the range 0 to 3600" --handshake-timeout -1)
  borg_sim_cli_test(idle_timeout_range "--idle-timeout: 5000 is not in the range 0 to 3600" --idle-timeout 5000)
  borg_sim_cli_test(idle_timeout_nan "--idle-timeout: 'nan' is not a number" --idle-timeout nan)
  borg_sim_cli_test(output_timeout_range "--output-timeout: -0.5 is not in the range 0 to 3600" --output-timeout -0.5)
  borg_sim_cli_test(output_timeout_word "--output-timeout: '3s' is not a number" --output-timeout 3s)
  borg_sim_cli_test(noise_range "--noise: 1.5 is not in the range 0 to 1" --noise 1.5)
  borg_sim_cli_test(noise_word "--noise: 'lots' is not a number" --noise lots)
  borg_sim_cli_test(noise_in_range "--noise-in: -0.1 is not in the range 0 to 1" --noise-in -0.1)
  borg_sim_cli_test(noise_seed "Could not convert: --noise-seed = x" --noise-seed x)
  borg_sim_cli_test(cut_mid_sip_zero "--cut-mid-sip: 0 is not in the range 1 to 1000000000" --cut-mid-sip 0)
  borg_sim_cli_test(cut_command_unknown "--cut-after-command: 'GRIPPR' is not a command name \\(as --log-commands prints them: SYNC0, SYNC1, SYNC2, [^)]*GRIPPER"
    --cut-after-command GRIPPR)
  borg_sim_cli_test(cut_command_count "--cut-after-command: '0' in 'GRIPPER:0' is not a count from 1" --cut-after-command GRIPPER:0)
  borg_sim_cli_test(cut_command_count_word "--cut-after-command: 'x' in 'VEL:x' is not a count from 1" --cut-after-command VEL:x)
  borg_sim_cli_test(cut_both "--cut-mid-sip excludes --cut-after-command" --cut-mid-sip 3 --cut-after-command VEL)
  borg_sim_cli_test(help_faults "--cut-mid-sip K.*--cut-after-command NAME\\[:N\\]" --help)
  borg_sim_cli_test(pty_and_port "--port excludes --pty" --pty ${CMAKE_CURRENT_BINARY_DIR}/never.pty --port 8101)
  borg_sim_cli_test(pty_and_bind "--bind excludes --pty" --pty ${CMAKE_CURRENT_BINARY_DIR}/never.pty --bind 127.0.0.1)
  file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/not-a-symlink "pioneer-sim must not replace this file\n")
  borg_sim_cli_test(pty_not_symlink "--pty: [^\n]*not-a-symlink exists and is not a symlink: not replacing it"
    --pty ${CMAKE_CURRENT_BINARY_DIR}/not-a-symlink)

  find_program(BORG_TIMEOUT_PROGRAM timeout)
  if(BORG_TIMEOUT_PROGRAM)
    add_test(NAME sim.cli.runs_and_stops
      COMMAND ${BORG_TIMEOUT_PROGRAM} --signal=INT 2 $<TARGET_FILE:pioneer-sim>
              --port 0 --world ${PROJECT_SOURCE_DIR}/sim/worlds/apartment.world)
    set_tests_properties(sim.cli.runs_and_stops PROPERTIES LABELS body TIMEOUT 20
      PASS_REGULAR_EXPRESSION "world 'apartment' from [^\n]*: [0-9]+ walls, 4 locations, 1 object.*listening on 127\\.0\\.0\\.1:[0-9]+.*stopped")
    add_test(NAME sim.cli.noise_line
      COMMAND ${BORG_TIMEOUT_PROGRAM} --signal=INT 1 $<TARGET_FILE:pioneer-sim>
              --port 0 --noise 0.25 --noise-in 0.5 --noise-seed 7 --handshake-timeout 2 --idle-timeout 0)
    set_tests_properties(sim.cli.noise_line PROPERTIES LABELS body TIMEOUT 20
      PASS_REGULAR_EXPRESSION "timeouts: handshake 2 s, idle off, output 3 s.*line noise: 0.25 of the bytes sent, 0.5 of the bytes received replaced \\(noise seed 7\\).*stopped")
    # --pty: the symlink is made, and removed at exit.
    add_test(NAME sim.cli.runs_on_pty
      COMMAND ${BORG_TIMEOUT_PROGRAM} --signal=INT 2 $<TARGET_FILE:pioneer-sim> --pty ${CMAKE_CURRENT_BINARY_DIR}/cli.pty)
    set_tests_properties(sim.cli.runs_on_pty PROPERTIES LABELS body TIMEOUT 20
      PASS_REGULAR_EXPRESSION "serving on pty /dev/pts/[0-9]+ \\([^\n]*cli\\.pty\\).*waiting for a client on [^\n]*cli\\.pty.*removed the symlink [^\n]*cli\\.pty.*stopped")
  endif()

  # --log-commands and --log-sips through a pipe, with a client on TCP.
  find_package(Python3 COMPONENTS Interpreter)
  if(Python3_FOUND)
    add_test(NAME sim.cli.log_lines
      COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/cli_log_lines.py $<TARGET_FILE:pioneer-sim>)
    set_tests_properties(sim.cli.log_lines PROPERTIES LABELS body TIMEOUT 30)
  endif()
endif()
