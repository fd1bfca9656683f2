# Benchmarks: selection-regret replays the Bernoulli bandits of Auer,
# Cesa-Bianchi and Fischer (2002) and a duration set-up for every selector.
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(Threads REQUIRED)

add_executable(selection-regret selection_regret.cpp)
target_link_libraries(selection-regret PRIVATE
  borg::borg CLI11::CLI11 fmt::fmt nlohmann_json::nlohmann_json Threads::Threads)
target_compile_options(selection-regret PRIVATE ${BORG_WARNINGS})

if(BORG_BUILD_TESTS)
  # Smoke test: a short run exits 0 and prints a JSON array of rows.
  add_test(NAME selection-regret-smoke
    COMMAND selection-regret --plays 2000 --seeds 3 --json)
  set_tests_properties(selection-regret-smoke PROPERTIES
    LABELS selection
    PASS_REGULAR_EXPRESSION "^\\[[ \t\r\n]*{.*\"best_arm_share\".*\"selector\".*}[ \t\r\n]*\\][ \t\r\n]*$")
endif()
