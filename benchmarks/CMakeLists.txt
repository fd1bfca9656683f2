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

# borg-bench: tick latency of borg against the same graphs written by hand
# (baselines/: the same semantics, and the bare if-chain).
find_package(benchmark REQUIRED)
add_executable(borg-bench tick_walk_and_grab.cpp)
borg_generate(TARGET borg-bench CONFIG ${PROJECT_SOURCE_DIR}/config/behaviors.config NAMESPACE robot)
target_link_libraries(borg-bench PRIVATE benchmark::benchmark)
target_compile_options(borg-bench PRIVATE ${BORG_WARNINGS})
target_include_directories(borg-bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/tests/support)
if(NOT BORG_SANITIZE)  # allocs_per_tick counts through a counting allocator; sanitizers own malloc
  target_compile_definitions(borg-bench PRIVATE BORG_COUNT_ALLOCATIONS)
  target_link_options(borg-bench PRIVATE -Wl,--wrap=malloc -Wl,--wrap=calloc -Wl,--wrap=realloc)
endif()

# The scaling benchmarks: for each N of BORG_BENCH_SCALING a tree of N
# running behaviors and its two hand-written baselines, written by
# scaling/make_scaling.py at configure time (again when the script changes),
# its header made by borg-gen at build time, and scaling/tick_scaling.cpp
# compiled for it into borg-bench.
set(BORG_BENCH_SCALING "10;100;1000" CACHE STRING "The graph sizes N of BM_tick_scaling_*/N")
find_package(Python3 REQUIRED COMPONENTS Interpreter)
set(scaling_script ${CMAKE_CURRENT_SOURCE_DIR}/scaling/make_scaling.py)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${scaling_script})
foreach(n IN LISTS BORG_BENCH_SCALING)
  if(NOT n MATCHES "^[1-9][0-9]*$")
    message(FATAL_ERROR "BORG_BENCH_SCALING: '${n}' is not a positive number of behaviors")
  endif()
  set(dir ${CMAKE_CURRENT_BINARY_DIR}/scaling_${n})
  file(MAKE_DIRECTORY ${dir})
  execute_process(
    COMMAND ${Python3_EXECUTABLE} ${scaling_script} ${n} --shape tree --namespace scaling_${n}
            --config ${dir}/scaling_${n}.config --cpp ${dir}/scaling_${n}_graph.hpp
    RESULT_VARIABLE rc ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "make_scaling.py ${n} failed: ${err}")
  endif()
  add_library(borg_scaling_${n} OBJECT scaling/tick_scaling.cpp)
  borg_generate(TARGET borg_scaling_${n} CONFIG ${dir}/scaling_${n}.config
                NAMESPACE scaling_${n} HEADER scaling_${n}.hpp)
  target_include_directories(borg_scaling_${n} PRIVATE ${dir} ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/tests/support)
  target_compile_definitions(borg_scaling_${n} PRIVATE
    BORG_SCALING_NAMESPACE=scaling_${n}
    BORG_SCALING_HEADER="scaling_${n}.hpp"
    BORG_SCALING_GRAPH="scaling_${n}_graph.hpp")
  if(NOT BORG_SANITIZE)
    target_compile_definitions(borg_scaling_${n} PRIVATE BORG_COUNT_ALLOCATIONS)
  endif()
  target_link_libraries(borg_scaling_${n} PRIVATE benchmark::benchmark)
  target_compile_options(borg_scaling_${n} PRIVATE ${BORG_WARNINGS})
  target_link_libraries(borg-bench PRIVATE borg_scaling_${n})
endforeach()

if(BORG_BUILD_TESTS)
  # borg-bench reports every benchmark, none fails, the scaling graphs run all
  # their instances and (where counted) no tick allocates. Not a timing test.
  set(counted --counted)
  if(BORG_SANITIZE)
    set(counted "")
  endif()
  add_test(NAME borg-bench-report
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_bench.py $<TARGET_FILE:borg-bench>
            --sizes ${BORG_BENCH_SCALING} ${counted})
  set_tests_properties(borg-bench-report PROPERTIES LABELS benchmarks TIMEOUT 300)
  # The same-semantics baselines are borg's semantics (tests/baselines).
  add_subdirectory(${PROJECT_SOURCE_DIR}/tests/baselines ${CMAKE_CURRENT_BINARY_DIR}/baselines_test)
  # Smoke test: a short run exits 0 and prints a JSON array of rows.
  add_test(NAME selection-regret-smoke
    COMMAND selection-regret --plays 2000 --seeds 3 --json)
  set_tests_properties(selection-regret-smoke PROPERTIES
    LABELS selection
    PASS_REGULAR_EXPRESSION "^\\[[ \t\r\n]*{.*\"best_arm_share\".*\"selector\".*}[ \t\r\n]*\\][ \t\r\n]*$")
endif()

# ------------------------------------------------------------ count guards
# borg-counts and the guards tests (label guards): instruction counts under
# callgrind and build counts, each against a limit (counts/thresholds.json).
add_subdirectory(counts)
