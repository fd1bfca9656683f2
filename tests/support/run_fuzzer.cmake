# Runs one fuzz test:
#   cmake -DNAME=... -DFUZZER=... -DCORPUS=... -DDICT=... -DWORK=... -DSECONDS=... -P run_fuzzer.cmake
#
# Copies the seed corpus to WORK/corpus (the fuzzer adds the inputs it finds
# there, never to the source tree), fuzzes for SECONDS and fails on any crash,
# leak, timeout (10 s for one input) or use of more than 2 GB. SECONDS=0 runs
# every seed once instead, without fuzzing.
foreach(var NAME FUZZER CORPUS DICT WORK SECONDS)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "run_fuzzer.cmake: -D${var}=... is required")
  endif()
endforeach()

file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}/corpus" "${WORK}/artifacts")
file(GLOB seeds "${CORPUS}/*")
file(COPY ${seeds} DESTINATION "${WORK}/corpus")

if(SECONDS STREQUAL "0")
  # Every seed once, no fuzzing: the regression run of the reproducers.
  file(GLOB inputs "${WORK}/corpus/*")
  set(mode -runs=1 ${inputs})
else()
  set(mode -max_total_time=${SECONDS} -dict=${DICT} -print_final_stats=1 "${WORK}/corpus")
endif()

execute_process(
  COMMAND "${FUZZER}"
    -timeout=10
    -rss_limit_mb=2048
    -artifact_prefix=${WORK}/artifacts/
    ${mode}
  WORKING_DIRECTORY "${WORK}"
  RESULT_VARIABLE result)

if(NOT result STREQUAL "0")
  file(GLOB artifacts "${WORK}/artifacts/*")
  if(NOT artifacts)
    set(artifacts "the last 'Running:' file above")
  endif()
  message(FATAL_ERROR "${NAME} failed (exit status ${result}); the input that did it: ${artifacts}\n"
                      "Reproduce with: ${FUZZER} <that file>")
endif()
