# tests/conditions: the condition DSL written in C++, against a hand-written
# schema and environment (test_schema.hpp).
borg_add_doctest(test_conditions
  SOURCES
    test_operators.cpp
    test_unknown.cpp
    test_queries.cpp
    test_params.cpp
    test_metadata.cpp
    test_support.cpp
    test_constexpr.cpp
  LABELS runtime conditions)
target_include_directories(test_conditions PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
