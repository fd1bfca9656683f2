find_package(doctest REQUIRED)

add_library(borg_doctest_main OBJECT support/doctest_main.cpp)
target_link_libraries(borg_doctest_main PUBLIC doctest::doctest)

# Flags that find Boost's headers for a compiler run outside a target (the
# compile-fail cases, the header checks, the documentation's code): -isystem
# for each of Boost's include directories the compiler does not search anyway
# (`-isystem /usr/include` would break libstdc++'s #include_next).
set(BORG_TEST_BOOST_FLAGS "")
set(borg_test_boost_dirs "")
if(TARGET Boost::headers)
  get_target_property(borg_test_boost_dirs Boost::headers INTERFACE_INCLUDE_DIRECTORIES)
endif()
if(NOT borg_test_boost_dirs)
  set(borg_test_boost_dirs ${Boost_INCLUDE_DIRS})
endif()
foreach(dir IN LISTS borg_test_boost_dirs)
  if(dir AND NOT dir IN_LIST CMAKE_CXX_IMPLICIT_INCLUDE_DIRECTORIES AND NOT dir STREQUAL "/usr/include")
    list(APPEND BORG_TEST_BOOST_FLAGS -isystem ${dir})
  endif()
endforeach()

# borg_add_doctest(<name> SOURCES <files...> LABELS <labels...> [LIBRARIES <libs...>])
# One doctest executable registered as one CTest test with the given labels.
function(borg_add_doctest name)
  cmake_parse_arguments(PARSE_ARGV 1 ARG "" "" "SOURCES;LABELS;LIBRARIES")
  add_executable(${name} ${ARG_SOURCES} $<TARGET_OBJECTS:borg_doctest_main>)
  target_link_libraries(${name} PRIVATE doctest::doctest borg::borg ${ARG_LIBRARIES})
  target_compile_options(${name} PRIVATE ${BORG_WARNINGS})
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES LABELS "${ARG_LABELS}")
endfunction()

# borg_count_allocations(<target>): the target counts every heap allocation
# (support/counting_allocator.hpp, included under BORG_COUNT_ALLOCATIONS).
# Not in sanitizer builds, whose runtimes own malloc: there allocation_count.hpp
# is still found and borg_test::allocations() is 0.
function(borg_count_allocations target)
  target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_FUNCTION_LIST_DIR}/support)
  if(BORG_SANITIZE)
    return()
  endif()
  target_compile_definitions(${target} PRIVATE BORG_COUNT_ALLOCATIONS)
  target_link_options(${target} PRIVATE -Wl,--wrap=malloc -Wl,--wrap=calloc -Wl,--wrap=realloc)
endfunction()

add_subdirectory(generator)
add_subdirectory(generator_errors)
add_subdirectory(random_configs)
add_subdirectory(conditions)
add_subdirectory(runtime)
add_subdirectory(footprint)
add_subdirectory(firmware)
add_subdirectory(selection)
add_subdirectory(graph_compile_fail)
add_subdirectory(compile_fail)
add_subdirectory(body_compile_fail)
add_subdirectory(user_types)
add_subdirectory(headers)
add_subdirectory(docs)
add_subdirectory(install)
add_subdirectory(body)
add_subdirectory(sim)
add_subdirectory(body_client)
if(TARGET fetch_cup AND TARGET pioneer-sim)  # examples may be off (BORG_BUILD_EXAMPLES=OFF): then no e2e tests
  add_subdirectory(e2e)
endif()
if(BORG_FUZZ)
  add_subdirectory(fuzz)
  add_subdirectory(fuzz_body)
endif()
