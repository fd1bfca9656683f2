# A project outside borg's tree: what a user of the installed package writes.
# tests/install/install_consumer.cmake configures a copy of it against a
# fresh `cmake --install` of the build tree (CMAKE_PREFIX_PATH=<prefix>).
cmake_minimum_required(VERSION 3.25)
project(borg_consumer LANGUAGES CXX)

find_package(borg 0.1 REQUIRED)

add_executable(consumer main.cpp)
borg_generate(TARGET consumer CONFIG behaviors.config NAMESPACE consumer_behaviors)

# The generated header must be warning-free in a user's strict build too.
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(consumer PRIVATE -Wall -Wextra -Wpedantic -Werror)
endif()
