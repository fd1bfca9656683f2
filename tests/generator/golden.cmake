# Runs borg-gen on CONFIG and compares header and graph with the golden files.
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")
get_filename_component(name "${CONFIG}" NAME)
file(COPY "${CONFIG}" DESTINATION "${WORK}")
execute_process(COMMAND "${BORG_GEN}" "${WORK}/${name}" -o "${WORK}/out.hpp" --dot "${WORK}/out.dot"
                        --namespace golden
                RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "borg-gen failed (${rc}):\n${err}")
endif()
foreach(pair "out.hpp;${EXPECTED_HEADER}" "out.dot;${EXPECTED_DOT}")
  list(GET pair 0 got)
  list(GET pair 1 want)
  execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files "${WORK}/${got}" "${want}" RESULT_VARIABLE diff)
  if(NOT diff EQUAL 0)
    execute_process(COMMAND diff -u "${want}" "${WORK}/${got}" OUTPUT_VARIABLE d)
    message(FATAL_ERROR "${WORK}/${got} differs from ${want}:\n${d}\n"
                        "If the change is intended, run scripts/update-golden.")
  endif()
endforeach()
