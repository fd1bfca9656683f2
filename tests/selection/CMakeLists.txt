# tests/selection: the selectors on simulated Bernoulli arms, the lessons the
# executive teaches them, retry_next, and the persistence of what they learned
# (against the behaviors of behaviors.config, generated as namespace sel).
borg_add_doctest(test_selection
  SOURCES
    test_policies.cpp
    test_feedback.cpp
    test_persistence.cpp
  LABELS selection)
borg_generate(TARGET test_selection CONFIG behaviors.config NAMESPACE sel)
target_include_directories(test_selection PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
