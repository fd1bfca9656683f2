# tests/runtime: the executive, instances, memory, selectors and trace
# against the behaviors of behaviors.config (generated as namespace rt),
# on simulated time.
borg_add_doctest(test_runtime
  SOURCES
    test_tick.cpp
    test_children.cpp
    test_memory.cpp
    test_selector.cpp
    test_trace.cpp
    test_storage.cpp
    test_example_a2.cpp
    test_building_blocks.cpp
    test_spelling.cpp
    test_failure_list.cpp
  LABELS runtime)
borg_generate(TARGET test_runtime CONFIG behaviors.config NAMESPACE rt)
target_include_directories(test_runtime PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})

# Array memory keys (arrays.config, namespace ak): the memory, the condition
# DSL and the executive.
borg_add_doctest(test_array_keys SOURCES test_array_keys.cpp LABELS runtime)
borg_generate(TARGET test_array_keys CONFIG arrays.config NAMESPACE ak HEADER arrays.hpp)

# Quiet ticks (quiet.config, namespace qt): skipped ticks are never seen.
borg_add_doctest(test_quiet_ticks SOURCES test_quiet_ticks.cpp LABELS runtime)
borg_generate(TARGET test_quiet_ticks CONFIG quiet.config NAMESPACE qt HEADER quiet.hpp)
