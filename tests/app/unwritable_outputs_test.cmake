# ctest helper: every command that writes checks its destination before it computes. Each
# command below gets an output path inside a regular file (a folder cannot be made there, also
# not as root) and must exit 3 at once, saying "nothing was run".
set(blocker "${WORK}/a_file")
file(MAKE_DIRECTORY "${WORK}")
file(WRITE "${blocker}" "not a folder\n")
set(bad "${blocker}/out")
set(commands
    "verify|--case|energy_balance|--json|${bad}/rows.json"
    "verify|--case|energy_balance|--out|${bad}"
    "modes|${SOURCE}/data/scenes/string_table_5_5.toml|--json|${bad}/modes.json"
    "run|${SOURCE}/data/scenes/bar_pulse.toml|--out|${bad}"
    "report|stability|--allow-dirty|--quick|--out|${bad}"
    "calibrate|--data|${SOURCE}/data/needle/figure_6_18_reconstructed.csv|--fit|law|--out|${bad}"
    "calibrate|--data|${SOURCE}/data/needle/figure_6_18_reconstructed.csv|--fit|damage|--out|${bad}")
foreach(c ${commands})
  string(REPLACE "|" ";" argv "${c}")
  execute_process(COMMAND "${STITCHSIM}" ${argv} RESULT_VARIABLE rc OUTPUT_VARIABLE out
                  ERROR_VARIABLE err TIMEOUT 60)
  if(NOT rc EQUAL 3 OR NOT err MATCHES "nothing was run")
    message(FATAL_ERROR "stitchsim ${argv}: exit ${rc}, expected 3 with \"nothing was run\"\n${err}")
  endif()
endforeach()
message(STATUS "every writing command refused an unwritable destination up front")
