# borg-gen: the host tool that reads behaviors.config. toml++ is used here
# only (header-only mode), never by the runtime headers.
find_path(BORG_TOMLPLUSPLUS_INCLUDE_DIR toml++/toml.h REQUIRED)
find_package(CLI11 REQUIRED)

add_library(borg_gen_core STATIC
  src/checker.cpp
  src/condition_parser.cpp
  src/config_loader.cpp
  src/diagnostics.cpp
  src/emit_dot.cpp
  src/emit_header.cpp
  src/generate.cpp
  src/names.cpp)
target_include_directories(borg_gen_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_include_directories(borg_gen_core SYSTEM PRIVATE ${BORG_TOMLPLUSPLUS_INCLUDE_DIR})
target_compile_options(borg_gen_core PRIVATE ${BORG_WARNINGS})
target_compile_features(borg_gen_core PUBLIC cxx_std_20)

add_executable(borg-gen main.cpp)
add_executable(borg::borg-gen ALIAS borg-gen)
target_link_libraries(borg-gen PRIVATE borg_gen_core CLI11::CLI11)
target_compile_options(borg-gen PRIVATE ${BORG_WARNINGS})
