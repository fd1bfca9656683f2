# Benchmarks: selection-regret replays the Bernoulli bandits of Auer,
# Cesa-Bianchi and Fischer (2002) and a duration set-up for every selector;
# borg-bench measures the tick.
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(Threads REQUIRED)

add_executable(selection-regret selection_regret.cpp)
target_link_libraries(selection-regret PRIVATE
  borg::borg CLI11::CLI11 fmt::fmt nlohmann_json::nlohmann_json Threads::Threads)
target_compile_options(selection-regret PRIVATE ${BORG_WARNINGS})

# borg-bench: tick latency of borg against the same logic written by hand.
find_package(benchmark REQUIRED)
add_executable(borg-bench tick_walk_and_grab.cpp)
borg_generate(TARGET borg-bench CONFIG ${PROJECT_SOURCE_DIR}/config/behaviors.config NAMESPACE robot)
target_link_libraries(borg-bench PRIVATE benchmark::benchmark)
target_compile_options(borg-bench PRIVATE ${BORG_WARNINGS})
if(NOT BORG_SANITIZE)  # allocs_per_tick counts through a counting allocator; sanitizers own malloc
  target_include_directories(borg-bench PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
  target_compile_definitions(borg-bench PRIVATE BORG_COUNT_ALLOCATIONS)
  target_link_options(borg-bench PRIVATE -Wl,--wrap=malloc -Wl,--wrap=calloc -Wl,--wrap=realloc)
endif()

if(BORG_BUILD_TESTS)
  # Smoke test: a short run exits 0 and prints a JSON array of rows.
  add_test(NAME selection-regret-smoke
    COMMAND selection-regret --plays 2000 --seeds 3 --json)
  set_tests_properties(selection-regret-smoke PROPERTIES
    LABELS selection
    PASS_REGULAR_EXPRESSION "^\\[[ \t\r\n]*{.*\"best_arm_share\".*\"selector\".*}[ \t\r\n]*\\][ \t\r\n]*$")
endif()
