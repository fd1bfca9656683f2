# tests/docs: the documentation's code is compiled. check_docs.py checks every
# ```cpp, ```c++ and ```toml block of README.md, docs/**/*.md and
# benchmarks/README.md as the directive above it says (an excerpt of a file
# that other tests build, a translation unit compiled with borg-gen's header,
# a config run through borg-gen); a block without a directive fails.
#   docs.blocks     the documentation
#   docs.checker    check_docs.py itself, on fixtures/good.md and fixtures/bad.md
#
# The blocks are compiled with the project's compiler and warnings, except
# the unused-entity ones (a snippet declares things to show them).

find_package(Python3 REQUIRED COMPONENTS Interpreter)

set(borg_docs_boost_flags "")
foreach(flag IN LISTS BORG_TEST_BOOST_FLAGS)  # -isystem DIR: one --cxxflag each
  list(APPEND borg_docs_boost_flags --cxxflag=${flag})
endforeach()
set(borg_docs_cxxflags --cxxflag=-std=c++${CMAKE_CXX_STANDARD} --cxxflag=-I${PROJECT_SOURCE_DIR}/include
                       ${borg_docs_boost_flags})
foreach(flag IN LISTS BORG_WARNINGS)
  list(APPEND borg_docs_cxxflags --cxxflag=${flag})
endforeach()
list(APPEND borg_docs_cxxflags --cxxflag=-Wno-unused)

set(borg_docs_args --root ${PROJECT_SOURCE_DIR} --borg-gen $<TARGET_FILE:borg::borg-gen> --cxx ${CMAKE_CXX_COMPILER}
                   ${borg_docs_cxxflags})

add_test(NAME docs.blocks
  COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/check_docs.py ${borg_docs_args}
          --work ${CMAKE_CURRENT_BINARY_DIR}/blocks)
add_test(NAME docs.checker
  COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/test_check_docs.py ${borg_docs_args}
          --work ${CMAKE_CURRENT_BINARY_DIR}/checker)
set_tests_properties(docs.blocks docs.checker PROPERTIES LABELS docs)
