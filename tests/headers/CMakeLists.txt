# tests/headers: every public header compiles alone. For each header under
# include/borg/ outside include/borg/detail/ (found by a glob when CMake
# configures; a new header re-runs the configure step and gets its test),
# header_alone.cpp includes it and nothing else, twice, and is compiled
# with the project's warnings (-fsyntax-only):
#   headers.<path>                  e.g. headers.body/serial_port.hpp
# Host-only (they need POSIX: file descriptors, sockets, termios):
# body/fd_transport.hpp, body/serial_port.hpp, body/tcp_client.hpp,
# sim/fd_session.hpp, sim/pty_server.hpp, sim/tcp_server.hpp,
# select/file_storage.hpp. Every other public header
# builds for a bare-metal target too (the firmware test builds some of them).
#
# The compiler matrix: BORG_COMPILER_MATRIX lists further compilers (e.g.
# "g++-11;clang++-15;clang++-16"), each checked in every C++ standard of
# BORG_MATRIX_STANDARDS (20;23 by default), or in those an entry names
# ("g++-12@23"), with -Werror added:
#   matrix.<compiler>.c++<std>.headers.<path>   the same check, for the compilers
#                                               of BORG_MATRIX_HEADERS_ALONE (those
#                                               with a standard library of their
#                                               own, g++-11: what a header must
#                                               include itself can differ there)
#   matrix.<compiler>.c++<std>.headers          every public header in one
#                                               translation unit, for the others
#                                               (the same code, so the same
#                                               warnings; which includes a header
#                                               needs is the suites' check, with
#                                               the same libstdc++)
#   matrix.<compiler>.c++<std>.walk_and_grab    examples/walk_and_grab compiled
#                                               with the header borg-gen made for
#                                               it: g++ at -O2 to an object file
#                                               (some of its warnings need the
#                                               optimizer's analysis), clang
#                                               -fsyntax-only (its warnings do not)
# (label matrix; the example needs BORG_BUILD_EXAMPLES and the built example's
# generated header).

set(BORG_COMPILER_MATRIX "" CACHE STRING
  "Further compilers that compile every public header alone and examples/walk_and_grab (tests matrix.*)")
set(BORG_MATRIX_STANDARDS "20;23" CACHE STRING "C++ standards of the compiler matrix")
set(BORG_MATRIX_HEADERS_ALONE "g++-11" CACHE STRING
  "Compilers of the matrix that compile each public header alone (the others: all in one translation unit)")

file(GLOB_RECURSE borg_public_headers CONFIGURE_DEPENDS
  RELATIVE ${PROJECT_SOURCE_DIR}/include ${PROJECT_SOURCE_DIR}/include/borg/*.hpp)
list(FILTER borg_public_headers EXCLUDE REGEX "^borg/detail/")
list(SORT borg_public_headers)
if(NOT borg_public_headers)
  message(FATAL_ERROR "tests/headers: no public header found under ${PROJECT_SOURCE_DIR}/include/borg")
endif()

set(borg_hdr_include_flags -I${PROJECT_SOURCE_DIR}/include ${BORG_TEST_BOOST_FLAGS})

set(borg_header_alone ${CMAKE_CURRENT_SOURCE_DIR}/header_alone.cpp)

# borg_std_flag(<var> <compiler> <std>): -std=c++<std>, or the name the
# compiler knew the standard by before it was published (clang 14-16 know
# C++23 as c++2b only).
function(borg_std_flag var compiler std)
  set(names c++${std})
  if(std STREQUAL "23")
    list(APPEND names c++2b)
  endif()
  foreach(name IN LISTS names)
    execute_process(COMMAND ${compiler} -std=${name} -fsyntax-only -x c++ /dev/null
                    RESULT_VARIABLE failed OUTPUT_QUIET ERROR_QUIET)
    if(NOT failed)
      set(${var} -std=${name} PARENT_SCOPE)
      return()
    endif()
  endforeach()
  message(FATAL_ERROR "tests/headers: ${compiler} knows none of -std=${names}")
endfunction()

# borg_add_header_tests(<prefix> <compiler> <std> <labels> <flags...>)
function(borg_add_header_tests prefix compiler std labels)
  borg_std_flag(std_flag ${compiler} ${std})
  foreach(header IN LISTS borg_public_headers)
    string(REGEX REPLACE "^borg/" "" name "${header}")
    add_test(NAME ${prefix}${name}
      COMMAND ${compiler} ${std_flag} -fsyntax-only ${ARGN} ${borg_hdr_include_flags}
              "-DBORG_HEADER=<${header}>" ${borg_header_alone})
    set_tests_properties(${prefix}${name} PROPERTIES LABELS "${labels}")
  endforeach()
endfunction()

borg_add_header_tests(headers. ${CMAKE_CXX_COMPILER} ${CMAKE_CXX_STANDARD} headers ${BORG_WARNINGS})

# Every public header in one translation unit (the matrix's check for most compilers).
set(borg_all_headers_source ${CMAKE_CURRENT_BINARY_DIR}/all_public_headers.cpp)
set(borg_all_headers_text "// Every public header of borg (tests/headers/CMakeLists.txt writes this file).\n")
foreach(header IN LISTS borg_public_headers)
  string(APPEND borg_all_headers_text "#include <${header}>\n")
endforeach()
string(APPEND borg_all_headers_text "int main() { return 0; }\n")
file(CONFIGURE OUTPUT ${borg_all_headers_source} CONTENT "${borg_all_headers_text}")

# borg_add_all_headers_test(<name> <compiler> <std> <labels> <flags...>)
function(borg_add_all_headers_test name compiler std labels)
  borg_std_flag(std_flag ${compiler} ${std})
  add_test(NAME ${name}
    COMMAND ${compiler} ${std_flag} -fsyntax-only ${ARGN} ${borg_hdr_include_flags} ${borg_all_headers_source})
  set_tests_properties(${name} PROPERTIES LABELS "${labels}")
endfunction()

# ---------------------------------------------------------------- the matrix
set(borg_matrix_warnings ${BORG_WARNINGS})
if(NOT "-Werror" IN_LIST borg_matrix_warnings)
  list(APPEND borg_matrix_warnings -Werror)
endif()
foreach(entry IN LISTS BORG_COMPILER_MATRIX)
  # COMPILER, or COMPILER@STD,STD... for those standards only.
  string(REPLACE "@" ";" entry "${entry}")
  list(POP_FRONT entry compiler)
  set(standards ${BORG_MATRIX_STANDARDS})
  if(entry)
    string(REPLACE "," ";" standards "${entry}")
  endif()
  find_program(borg_matrix_path_${compiler} NAMES ${compiler} NO_CACHE)
  if(NOT borg_matrix_path_${compiler})
    message(FATAL_ERROR "BORG_COMPILER_MATRIX: compiler '${compiler}' not found (install it, or remove it from the list)")
  endif()
  set(path ${borg_matrix_path_${compiler}})
  foreach(std IN LISTS standards)
    set(prefix matrix.${compiler}.c++${std})
    if(compiler IN_LIST BORG_MATRIX_HEADERS_ALONE)
      borg_add_header_tests(${prefix}.headers. ${path} ${std} "matrix;headers" ${borg_matrix_warnings})
    else()
      borg_add_all_headers_test(${prefix}.headers ${path} ${std} "matrix;headers" ${borg_matrix_warnings})
    endif()
    if(TARGET walk_and_grab)
      # The example as its own build compiles it, with this compiler and
      # standard; the header is the one borg-gen wrote for the example.
      get_target_property(example_dir walk_and_grab SOURCE_DIR)
      get_target_property(example_bin walk_and_grab BINARY_DIR)
      borg_std_flag(std_flag ${path} ${std})
      if(compiler MATCHES "clang")
        set(build_flags -fsyntax-only)
      else()
        set(build_flags -O2 -c -o ${CMAKE_CURRENT_BINARY_DIR}/${prefix}.walk_and_grab.o)
      endif()
      add_test(NAME ${prefix}.walk_and_grab
        COMMAND ${path} ${std_flag} ${build_flags} ${borg_matrix_warnings} ${borg_hdr_include_flags}
                -I${example_bin}/borg_generated/walk_and_grab ${example_dir}/main.cpp)
      set_tests_properties(${prefix}.walk_and_grab PROPERTIES LABELS "matrix;examples")
    endif()
  endforeach()
endforeach()
