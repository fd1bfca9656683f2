# What the runtime costs: no allocation on the tick, and it builds for
# firmware-like targets (no exceptions, no RTTI).

borg_add_doctest(test_no_allocation SOURCES test_no_allocation.cpp LABELS runtime)
borg_generate(TARGET test_no_allocation CONFIG ${PROJECT_SOURCE_DIR}/config/behaviors.config NAMESPACE robot)
target_include_directories(test_no_allocation PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
borg_count_allocations(test_no_allocation)  # not in sanitizer builds: there the runs are checked without counting

add_executable(test_no_exceptions no_exceptions.cpp)
borg_generate(TARGET test_no_exceptions CONFIG ${PROJECT_SOURCE_DIR}/config/behaviors.config NAMESPACE robot)
target_include_directories(test_no_exceptions PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(test_no_exceptions PRIVATE ${BORG_WARNINGS} -fno-exceptions -fno-rtti)
add_test(NAME test_no_exceptions COMMAND test_no_exceptions)
set_tests_properties(test_no_exceptions PROPERTIES LABELS runtime)

# A user's control loop (start, perceive + tick, stop), compiled optimized,
# must not be laid out as cold code (see control_loop.cpp).
add_library(control_loop_placement_obj OBJECT control_loop.cpp)
borg_generate(TARGET control_loop_placement_obj CONFIG ${PROJECT_SOURCE_DIR}/config/behaviors.config NAMESPACE robot)
target_include_directories(control_loop_placement_obj PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(control_loop_placement_obj PRIVATE borg::borg)
target_compile_options(control_loop_placement_obj PRIVATE ${BORG_WARNINGS} -O2)
add_test(NAME control_loop_placement
  COMMAND ${CMAKE_COMMAND} -DOBJDUMP=${CMAKE_OBJDUMP} "-DOBJECT=$<TARGET_OBJECTS:control_loop_placement_obj>"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/control_loop_placement.cmake)
set_tests_properties(control_loop_placement PROPERTIES LABELS runtime)
