# borg-gen's command line: exit statuses, nothing written on errors, and an
# old output left as it was.
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")

# expect(<message> <condition...>): fails the test with the message unless
# the condition (as if() reads it) holds.
function(expect what)
  if(NOT (${ARGN}))
    message(FATAL_ERROR "borg-gen CLI: ${what}")
  endif()
endfunction()

# A good config: header and graph written, status 0, no temporary left.
execute_process(COMMAND "${BORG_GEN}" "${SOURCE}/config/behaviors.config" -o "${WORK}/good.hpp" --dot "${WORK}/good.dot"
                RESULT_VARIABLE rc ERROR_VARIABLE err)
expect("good config: status ${rc}: ${err}" rc EQUAL 0)
expect("good config: no header" EXISTS ${WORK}/good.hpp)
file(READ "${WORK}/good.dot" dot)
string(FIND "${dot}" "digraph behaviors" at)
expect("good config: no graph" at GREATER -1)

# The seed's file as written: each undeclared name with its place, status 1,
# no output, and an output from before left untouched.
file(WRITE "${WORK}/seed.hpp" "old content\n")
execute_process(COMMAND "${BORG_GEN}" "${SOURCE}/tests/configs/seed.config" -o "${WORK}/seed.hpp" --dot "${WORK}/seed.dot"
                RESULT_VARIABLE rc ERROR_VARIABLE err)
expect("seed config: status ${rc}, expected 1" rc EQUAL 1)
foreach(want "seed.config:2:26: error: undeclared memory key 'locations'"
             "seed.config:2:39: error: undeclared parameter 'self.location'"
             "seed.config:7:22: error: undeclared memory key 'emptytable'"
             "3 errors in")
  string(FIND "${err}" "${want}" at)
  expect("seed config: missing '${want}' in:\n${err}" at GREATER -1)
endforeach()
file(READ "${WORK}/seed.hpp" old)
expect("seed config: the old output was changed" old STREQUAL "old content\n")
expect("seed config: a graph was written" NOT EXISTS ${WORK}/seed.dot)

# A config that does not exist, and a missing -o.
execute_process(COMMAND "${BORG_GEN}" "${WORK}/none.config" -o "${WORK}/none.hpp" RESULT_VARIABLE rc ERROR_VARIABLE err)
expect("missing config: status ${rc}" rc EQUAL 1)
string(FIND "${err}" "cannot read ${WORK}/none.config" at)
expect("missing config: message: ${err}" at GREATER -1)
execute_process(COMMAND "${BORG_GEN}" "${SOURCE}/config/behaviors.config" RESULT_VARIABLE rc ERROR_VARIABLE err)
expect("no -o: status ${rc}" NOT rc EQUAL 0)

# An output directory that does not exist: a clear error, nothing left behind.
execute_process(COMMAND "${BORG_GEN}" "${SOURCE}/config/behaviors.config" -o "${WORK}/no/such/dir/x.hpp"
                RESULT_VARIABLE rc ERROR_VARIABLE err)
expect("bad output dir: status ${rc}" rc EQUAL 1)
string(FIND "${err}" "cannot create a file beside ${WORK}/no/such/dir/x.hpp" at)
expect("bad output dir: message: ${err}" at GREATER -1)

# A bad namespace.
execute_process(COMMAND "${BORG_GEN}" "${SOURCE}/config/behaviors.config" -o "${WORK}/ns.hpp" --namespace "9lives"
                RESULT_VARIABLE rc ERROR_VARIABLE err)
expect("bad namespace: status ${rc}" rc EQUAL 1)
expect("bad namespace: a header was written" NOT EXISTS ${WORK}/ns.hpp)

# --check writes nothing.
execute_process(COMMAND "${BORG_GEN}" "${SOURCE}/config/behaviors.config" --check RESULT_VARIABLE rc)
expect("--check: status ${rc}" rc EQUAL 0)

file(GLOB leftovers "${WORK}/*.tmp.*")
expect("temporary files left: ${leftovers}" NOT leftovers)

# The README's example of mistakes: each reported where it is.
execute_process(COMMAND "${BORG_GEN}" "${SOURCE}/tests/configs/mistakes.config" -o "${WORK}/m.hpp"
                RESULT_VARIABLE rc ERROR_VARIABLE err)
expect("mistakes: status ${rc}" rc EQUAL 1)
foreach(want "mistakes.config:9:26: error: undeclared memory key 'cup.holdng'; did you mean 'cup.holding'?"
             "mistakes.config:12:41: error: type mismatch: '==' compares bool 'cup.holding' with the string 'kitchen'"
             "mistakes.config:15:39: error: 'garage' is not a member of enumeration 'location'"
             "mistakes.config:16:62: error: '=' is assignment, not a comparison; write '==' to compare"
             "4 errors in")
  string(FIND "${err}" "${want}" at)
  expect("mistakes: missing '${want}' in:\n${err}" at GREATER -1)
endforeach()

# Several config files read as one: a robot's fragment and the behaviors using it.
execute_process(COMMAND "${BORG_GEN}" "${SOURCE}/tests/configs/multi/robot.config" "${SOURCE}/tests/configs/multi/behaviors.config"
                        -o "${WORK}/multi.hpp" RESULT_VARIABLE rc ERROR_VARIABLE err)
expect("two configs: status ${rc}: ${err}" rc EQUAL 0)
file(READ "${WORK}/multi.hpp" multi)
foreach(want "from robot.config and behaviors.config" "\"behaviors.config:4:18\"" "struct robot_x" "enum class side")
  string(FIND "${multi}" "${want}" at)
  expect("two configs: '${want}' not in the header" at GREATER -1)
endforeach()
# An error in the second file names that file; a key declared in both is reported.
execute_process(COMMAND "${BORG_GEN}" "${SOURCE}/tests/configs/multi/robot.config" "${SOURCE}/tests/configs/multi/bad.config"
                        -o "${WORK}/multi_bad.hpp" RESULT_VARIABLE rc ERROR_VARIABLE err)
expect("bad second config: status ${rc}" rc EQUAL 1)
foreach(want "bad.config:2:1: error: memory key 'robot.x' is declared twice"
             "bad.config:5:26: error: undeclared memory key 'robot.y'")
  string(FIND "${err}" "${want}" at)
  expect("bad second config: missing '${want}' in:\n${err}" at GREATER -1)
endforeach()
expect("bad second config: a header was written" NOT EXISTS ${WORK}/multi_bad.hpp)

# --max-errors: the first N errors, then a count of the rest; 0 shows all;
# a negative number is refused before anything is read.
execute_process(COMMAND "${BORG_GEN}" "${SOURCE}/tests/configs/mistakes.config" -o "${WORK}/m.hpp" --max-errors 1
                RESULT_VARIABLE rc ERROR_VARIABLE err)
expect("--max-errors 1: status ${rc}" rc EQUAL 1)
foreach(want "mistakes.config:9:26: error: undeclared memory key 'cup.holdng'"
             "borg-gen: 3 more errors not shown (--max-errors 0 shows every error)"
             "4 errors in")
  string(FIND "${err}" "${want}" at)
  expect("--max-errors 1: missing '${want}' in:\n${err}" at GREATER -1)
endforeach()
string(FIND "${err}" "mistakes.config:12:41" at)
expect("--max-errors 1: the second error was printed:\n${err}" at EQUAL -1)
execute_process(COMMAND "${BORG_GEN}" "${SOURCE}/tests/configs/mistakes.config" -o "${WORK}/m.hpp" --max-errors 0
                RESULT_VARIABLE rc ERROR_VARIABLE err)
string(FIND "${err}" "mistakes.config:16:62" at)
expect("--max-errors 0: the last error is missing:\n${err}" at GREATER -1)
execute_process(COMMAND "${BORG_GEN}" "${SOURCE}/tests/configs/mistakes.config" -o "${WORK}/m.hpp" --max-errors -3
                RESULT_VARIABLE rc ERROR_VARIABLE err)
expect("--max-errors -3: status ${rc}, expected 2" rc EQUAL 2)
string(FIND "${err}" "--max-errors is a number of errors to print, 0 (all) or more, not -3" at)
expect("--max-errors -3: message: ${err}" at GREATER -1)
expect("--max-errors -3: a header was written" NOT EXISTS ${WORK}/m.hpp)
