find_package(doctest REQUIRED)

add_library(borg_doctest_main OBJECT support/doctest_main.cpp)
target_link_libraries(borg_doctest_main PUBLIC doctest::doctest)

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

add_subdirectory(generator)
add_subdirectory(generator_errors)
add_subdirectory(conditions)
add_subdirectory(compile_fail)
add_subdirectory(install)
if(BORG_FUZZ)
  add_subdirectory(fuzz)
endif()
