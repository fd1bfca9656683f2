# tests/baselines: borg-bench's same-semantics baselines against borg's
# executive, tick by tick on scripted and random perception (label
# benchmarks): walk_and_grab (benchmarks/baselines/walk_and_grab.hpp) and
# the scaling graphs of benchmarks/scaling/make_scaling.py in each shape,
# small and with timeouts short enough to pass.
find_package(doctest REQUIRED)  # its imported target is per directory (this one may be added from benchmarks/)
find_package(Python3 REQUIRED COMPONENTS Interpreter)

borg_add_doctest(test_baselines
  SOURCES test_walk_and_grab_baseline.cpp
  LABELS benchmarks)
borg_generate(TARGET test_baselines CONFIG ${PROJECT_SOURCE_DIR}/config/behaviors.config NAMESPACE robot)
target_include_directories(test_baselines PRIVATE ${PROJECT_SOURCE_DIR}/benchmarks)

set(baselines_scaling_script ${PROJECT_SOURCE_DIR}/benchmarks/scaling/make_scaling.py)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${baselines_scaling_script})
# shape:N:form of the same-semantics graph's tick (make_scaling.py --baseline-form)
foreach(case IN ITEMS tree:30:straight tree:30:loop wide:12:straight chain:9:straight chain:9:loop)
  string(REPLACE ":" ";" parts ${case})
  list(GET parts 0 shape)
  list(GET parts 1 n)
  list(GET parts 2 form)
  set(ns baselines_${shape}_${form})
  set(dir ${CMAKE_CURRENT_BINARY_DIR}/${ns})
  file(MAKE_DIRECTORY ${dir})
  execute_process(
    COMMAND ${Python3_EXECUTABLE} ${baselines_scaling_script} ${n} --shape ${shape} --timeout 2.0 --baseline-form ${form}
            --namespace ${ns} --config ${dir}/${ns}.config --cpp ${dir}/${ns}_graph.hpp
    RESULT_VARIABLE rc ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "make_scaling.py ${n} --shape ${shape} --baseline-form ${form} failed: ${err}")
  endif()
  add_library(test_baselines_${shape}_${form} OBJECT test_scaling_baseline.cpp)
  borg_generate(TARGET test_baselines_${shape}_${form} CONFIG ${dir}/${ns}.config NAMESPACE ${ns} HEADER ${ns}.hpp)
  target_include_directories(test_baselines_${shape}_${form} PRIVATE ${dir} ${PROJECT_SOURCE_DIR}/benchmarks)
  target_compile_definitions(test_baselines_${shape}_${form} PRIVATE
    BORG_SCALING_NAMESPACE=${ns} BORG_SCALING_HEADER="${ns}.hpp" BORG_SCALING_GRAPH="${ns}_graph.hpp"
    BORG_SCALING_SHAPE="${shape}/${form}")
  target_link_libraries(test_baselines_${shape}_${form} PRIVATE doctest::doctest borg::borg)
  target_compile_options(test_baselines_${shape}_${form} PRIVATE ${BORG_WARNINGS})
  target_link_libraries(test_baselines PRIVATE test_baselines_${shape}_${form})
endforeach()
