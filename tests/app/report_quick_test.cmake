# ctest helper: `stitchsim report NAME --quick --allow-dirty --out OUT` must exit 0 and write
# OUT/NAME.md whole (its header marks the quick run, its last line the report's run time) and
# every CSV and PNG the markdown names. A PNG the report says is missing fails too: the
# launcher installs python3-matplotlib, so a missing plot is a broken plot script.
# What the numbers say is the full report's business; this tests that every report is made.
file(REMOVE_RECURSE "${OUT}")
execute_process(COMMAND "${STITCHSIM}" report "${NAME}" --quick --allow-dirty --jobs 2
                        --out "${OUT}"
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "stitchsim report ${NAME} --quick exited ${rc}\n${out}\n${err}")
endif()
if(NOT EXISTS "${OUT}/${NAME}.md")
  message(FATAL_ERROR "no ${OUT}/${NAME}.md\n${err}")
endif()
file(READ "${OUT}/${NAME}.md" report)
foreach(expected "**Quick run (`--quick`)" "- commit: `" "Report run time: ")
  string(FIND "${report}" "${expected}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "${NAME}.md lacks \"${expected}\":\n${report}")
  endif()
endforeach()
if(report MATCHES "\\*\\*PNG [^ ]+ is missing: [^*]*")
  message(FATAL_ERROR "${NAME}.md: ${CMAKE_MATCH_0}")
endif()
string(REGEX MATCHALL "\\(${NAME}[a-z_]*\\.png\\)" images "${report}")
foreach(image ${images})
  string(REGEX REPLACE "[()]" "" png "${image}")
  string(REPLACE ".png" ".csv" csv "${png}")
  foreach(f "${png}" "${csv}")
    if(NOT EXISTS "${OUT}/${f}")
      message(FATAL_ERROR "${NAME}.md shows ${png}, but ${OUT}/${f} was not written")
    endif()
  endforeach()
endforeach()
message(STATUS "${NAME}.md and ${images} written")
