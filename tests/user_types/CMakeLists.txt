# tests/user_types: what borg takes from user code (include/borg/concepts/)
# and the hook forms the executive calls, against the behaviors of
# tests/graph_compile_fail/behaviors.config (generated as namespace ut).
# The build errors of the other forms are compile-fail cases
# (tests/graph_compile_fail).
borg_add_doctest(test_user_types SOURCES test_concepts.cpp LABELS runtime)
borg_generate(TARGET test_user_types CONFIG ${PROJECT_SOURCE_DIR}/tests/graph_compile_fail/behaviors.config NAMESPACE ut)

# Every form of hook users write is called.
borg_add_doctest(test_hook_forms SOURCES test_hook_forms.cpp LABELS runtime)
borg_generate(TARGET test_hook_forms CONFIG hook_forms.config NAMESPACE hf)

# The header with BORG_CHECK_EVERY_ONE_EDIT_HOOK_NAME: every one-edit name is probed.
borg_add_doctest(test_user_types_every_one_edit_name SOURCES test_every_one_edit_name.cpp LABELS runtime)

# The lists of names near the hooks are what scripts/similar_hook_names.py writes.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME similar_hook_names
  COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/similar_hook_names.py
          --check ${PROJECT_SOURCE_DIR}/include/borg/detail/similar_hook_names.hpp)
add_test(NAME similar_hook_names.every_one_edit
  COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/similar_hook_names.py --all
          --check ${PROJECT_SOURCE_DIR}/include/borg/detail/one_edit_hook_names.hpp)
set_tests_properties(similar_hook_names similar_hook_names.every_one_edit PROPERTIES LABELS generator)
