# tests/install: borg as an installed package, and borg_generate() in use.

# install_consumer: `cmake --install` this build tree into a fresh prefix,
# then configure, build and run consumer/ (an outside project doing
# find_package(borg) and borg_generate()) against it with the same generator
# and compiler; change its behaviors.config and check the header is made
# again; break the config and check the build fails with borg-gen's message.
# The settings travel in a file so that lists and spaces need no quoting.
file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/install_consumer_settings.cmake @ONLY CONTENT [==[
set(BUILD_DIR [[@PROJECT_BINARY_DIR@]])
set(SOURCE [[@CMAKE_CURRENT_SOURCE_DIR@/consumer]])
set(WORK [[@CMAKE_CURRENT_BINARY_DIR@/install_consumer]])
set(GENERATOR [[@CMAKE_GENERATOR@]])
set(GENERATOR_PLATFORM [[@CMAKE_GENERATOR_PLATFORM@]])
set(GENERATOR_TOOLSET [[@CMAKE_GENERATOR_TOOLSET@]])
set(MAKE_PROGRAM [[@CMAKE_MAKE_PROGRAM@]])
set(CXX_COMPILER [[@CMAKE_CXX_COMPILER@]])
set(CXX_FLAGS [[@CMAKE_CXX_FLAGS@]])
set(PREFIX_PATH [[@CMAKE_PREFIX_PATH@]])
set(BOOST_DIR [[@Boost_DIR@]])
]==])
add_test(NAME install_consumer
  COMMAND ${CMAKE_COMMAND}
    -DSETTINGS=${CMAKE_CURRENT_BINARY_DIR}/install_consumer_settings.cmake
    -DCONFIG=$<CONFIG>
    -P ${CMAKE_CURRENT_SOURCE_DIR}/install_consumer.cmake)
set_tests_properties(install_consumer PROPERTIES LABELS install TIMEOUT 900)

# borg_generate() in this tree, called from a subdirectory for a target of
# this directory, with CONFIG relative to that subdirectory and DOT in a
# directory that does not exist yet.
add_executable(install_intree_consumer consumer/main.cpp)
target_compile_options(install_intree_consumer PRIVATE ${BORG_WARNINGS})
add_subdirectory(intree)
add_test(NAME install_intree_consumer COMMAND install_intree_consumer)
set_tests_properties(install_intree_consumer PROPERTIES LABELS install
  PASS_REGULAR_EXPRESSION "^consumer: 2 behaviors: switch_on paint; paint\\(green, front\\)\n$")
add_test(NAME install_intree_dot
  COMMAND ${CMAKE_COMMAND} -E cat ${CMAKE_CURRENT_BINARY_DIR}/intree/graphs/consumer.dot)
set_tests_properties(install_intree_dot PROPERTIES LABELS install
  PASS_REGULAR_EXPRESSION "^digraph behaviors {.*\n *\"behavior:paint\" \\[")
