# pioneer-sim: a simulated Pioneer 3-DX (p3dx-sh) serving ARCOS over TCP,
# built on the headers of include/borg/sim. worlds/ holds example worlds.
find_package(fmt REQUIRED)
find_package(CLI11 REQUIRED)

add_executable(pioneer-sim main.cpp)
target_link_libraries(pioneer-sim PRIVATE borg::borg fmt::fmt CLI11::CLI11)
target_compile_options(pioneer-sim PRIVATE ${BORG_WARNINGS})
