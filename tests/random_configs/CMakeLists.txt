# The random-config property test: every config borg-gen accepts compiles
# (g++ and clang++, -std=c++20 and -std=gnu++20, -Wall -Wextra -Wpedantic
# -Werror) with stub implementations, and its graph starts and ticks.
#
# CI runs a fixed slice of seeds (deterministic: gen_config.py draws
# everything from random.Random(seed)) and every case in regressions/. A
# longer run over any seed range is one command:
#   tests/random_configs/run.py --seeds 1000-1999 --jobs 2
find_package(Python3 REQUIRED COMPONENTS Interpreter)
find_program(BORG_RANDOM_GXX NAMES g++ REQUIRED)
find_program(BORG_RANDOM_CLANGXX NAMES clang++ clang++-14 REQUIRED)
set(BORG_RANDOM_CONFIG_SEEDS "1-40" CACHE STRING "Seeds the random_configs test runs (run.py --seeds)")

# (selftest.py gives run.py its own --borg-gen: a broken one)
set(run_options
  --include ${PROJECT_SOURCE_DIR}/include
  --gxx ${BORG_RANDOM_GXX} --clangxx ${BORG_RANDOM_CLANGXX}
  --jobs 2)
if(BORG_SANITIZE)
  list(APPEND run_options --sanitize ${BORG_SANITIZE})
endif()

add_test(NAME random_configs
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/run.py
    --seeds ${BORG_RANDOM_CONFIG_SEEDS} --regressions ${CMAKE_CURRENT_SOURCE_DIR}/regressions
    --work ${CMAKE_CURRENT_BINARY_DIR}/work --findings ${CMAKE_CURRENT_BINARY_DIR}/findings
    --borg-gen $<TARGET_FILE:borg-gen> ${run_options})
set_tests_properties(random_configs PROPERTIES LABELS "generator;random-configs" TIMEOUT 1200)

# The runner itself: a plain config passes, and a borg-gen that crashes, hangs,
# reports an error without a place, or writes a header that does not compile
# or a graph that aborts, fails the run.
add_test(NAME random_configs.selftest
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/selftest/selftest.py $<TARGET_FILE:borg-gen>
    --work ${CMAKE_CURRENT_BINARY_DIR}/selftest --modes g++:gnu++20:run ${run_options})
set_tests_properties(random_configs.selftest PROPERTIES LABELS "generator;random-configs" TIMEOUT 600)
