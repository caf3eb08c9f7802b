# ctest helper: `stitchsim run` refuses, before it starts, a run estimated above the step limit
# (duration_s = 1e300: exit 3 naming [solver] max_steps), runs it when [solver] max_steps is
# set (stopping at that many steps, exit 1), and refuses a device as the scene (exit 3).
file(MAKE_DIRECTORY "${WORK}")
file(READ "${SOURCE}/data/scenes/bar_pulse.toml" scene)
string(REGEX REPLACE "duration_s = [^\n]*" "duration_s = 1e300" long "${scene}")
file(WRITE "${WORK}/long.toml" "${long}")
string(REGEX REPLACE "duration_s = [^\n]*" "duration_s = 1e300\nmax_steps = 50" capped "${scene}")
file(WRITE "${WORK}/capped.toml" "${capped}")
execute_process(COMMAND "${STITCHSIM}" run "${WORK}/long.toml" --out "${WORK}/long" --quiet
                RESULT_VARIABLE rc ERROR_VARIABLE err OUTPUT_QUIET TIMEOUT 60)
if(NOT rc EQUAL 3 OR NOT err MATCHES "set \\[solver\\] max_steps")
  message(FATAL_ERROR "duration_s = 1e300: exit ${rc}, expected 3 naming max_steps\n${err}")
endif()
execute_process(COMMAND "${STITCHSIM}" run "${WORK}/capped.toml" --out "${WORK}/capped" --quiet
                RESULT_VARIABLE rc ERROR_VARIABLE err OUTPUT_QUIET TIMEOUT 60)
if(NOT rc EQUAL 1 OR NOT err MATCHES "step limit 50")
  message(FATAL_ERROR "max_steps = 50: exit ${rc}, expected 1 at the step limit\n${err}")
endif()
execute_process(COMMAND "${STITCHSIM}" run /dev/zero --out "${WORK}/zero"
                RESULT_VARIABLE rc ERROR_VARIABLE err OUTPUT_QUIET TIMEOUT 60)
if(NOT rc EQUAL 3 OR NOT err MATCHES "not a regular file")
  message(FATAL_ERROR "run /dev/zero: exit ${rc}, expected 3\n${err}")
endif()
message(STATUS "run limits refused up front")
