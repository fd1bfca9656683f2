# Runs borg-gen on CONFIG (namespace hostile) and builds SOURCE with the
# header, with every compiler of COMPILERS in every mode of STDS, warnings
# as errors, then runs each program. Fails naming the compiler and mode and
# showing the first errors. COMPILERS and STDS are separated by '|'.
string(REPLACE "|" ";" COMPILERS "${COMPILERS}")
string(REPLACE "|" ";" STDS "${STDS}")
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")
execute_process(COMMAND "${BORG_GEN}" "${CONFIG}" -o "${WORK}/hostile_names.hpp" --namespace hostile
                RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "borg-gen refused ${CONFIG} (${rc}):\n${err}")
endif()
set(failures "")
foreach(compiler IN LISTS COMPILERS)
  foreach(std IN LISTS STDS)
    get_filename_component(name "${compiler}" NAME)
    set(program "${WORK}/hostile_names_${name}_${std}")
    execute_process(
      COMMAND "${compiler}" -std=${std} -Wall -Wextra -Wpedantic -Werror -I "${INCLUDE}" -I "${WORK}"
              "${SOURCE}" -o "${program}"
      RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
    if(NOT rc EQUAL 0)
      string(SUBSTRING "${out}" 0 4000 first)
      string(APPEND failures "${name} -std=${std} does not compile the header:\n${first}\n")
      continue()
    endif()
    execute_process(COMMAND "${program}" RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
    if(NOT rc EQUAL 0)
      string(APPEND failures "${name} -std=${std}: the program exits with ${rc}:\n${out}\n")
    else()
      message(STATUS "${name} -std=${std}: ${out}")
    endif()
  endforeach()
endforeach()
if(failures)
  message(FATAL_ERROR "${failures}")
endif()
