# ctest helper: the damage fit end to end on the command line, on a tiny needle scene (SCENE):
# `calibrate --synthesize` makes a curve at eps_D = 1.3, G_f = 10 J/m^2 plus noise, then
# `calibrate --fit damage --bootstrap 2 --profile --truth ...` must exit 0 (or 1 for a local
# minimum, then 0 when refitted from the point it names) and write its report
# with every section (fit, bootstrap, slices, profiles with a verdict per parameter, round trip)
# and a fitted curve with one row per data point. What the numbers say is tested in
# tests/calibration (DamageRoundTrip, DamageFit); this tests that the command says it.
file(REMOVE_RECURSE "${OUT}")
file(MAKE_DIRECTORY "${OUT}")
set(curve "${OUT}/synthetic.csv")
execute_process(COMMAND "${STITCHSIM}" calibrate --synthesize "${curve}" --scene "${SCENE}"
                        --params eps_D=1.3,log10_G_f_J_m2=1,mu=0.3 --d-mm 0.5:6:0.5
                        --noise-n 0.1 --seed 3
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "calibrate --synthesize exited ${rc}\n${out}\n${err}")
endif()
# --scan 4 (4 x 4, the scan before the default became 8 x 3): on this scene its fit stops in a
# local minimum, which exercises the warning and the refit below.
set(fit_args --data "${curve}" --scene "${SCENE}" --fit damage --bootstrap 2 --profile --scan 4
             --threads 2 --quiet --truth eps_D=1.3,log10_G_f_J_m2=1 --out "${OUT}")
execute_process(COMMAND "${STITCHSIM}" calibrate ${fit_args}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
# Exit 1 with a report is the fit that a profile point beats (a local minimum): the message and
# the report must say so and give the --params to refit from, and the refit from there must
# exit 0 without the warning (on this scene the fit from the 4 x 4 scan stops at eps_D 0.43, the
# profiles find 1.3: the first case).
if(rc EQUAL 1)
  file(READ "${OUT}/calibration.md" report)
  string(FIND "${report}" "The fit is a local minimum" at)
  if(at EQUAL -1 OR NOT err MATCHES "local minimum")
    message(FATAL_ERROR "calibrate --fit damage exited 1 without the local-minimum warning\n${err}")
  endif()
  if(NOT err MATCHES "--params ([^ ]+) ")
    message(FATAL_ERROR "the local-minimum warning gives no --params:\n${err}")
  endif()
  set(start "${CMAKE_MATCH_1}")
  execute_process(COMMAND "${STITCHSIM}" calibrate ${fit_args} --params "${start}"
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "the refit from --params ${start} exited ${rc}\n${out}\n${err}")
  endif()
elseif(NOT rc EQUAL 0)
  message(FATAL_ERROR "calibrate --fit damage exited ${rc}\n${out}\n${err}")
endif()
file(READ "${OUT}/calibration.md" report)
string(FIND "${report}" "The fit is a local minimum" at)
if(NOT at EQUAL -1)
  message(FATAL_ERROR "exit 0, yet the report says the fit is a local minimum:\n${report}")
endif()
foreach(expected
        "## Data"
        "## Profiles of the cost (the other parameters refitted)"
        "then Brent's method between the best one's neighbours"
        "; continuation: "
        "**eps_D**: "
        "**log10_G_f_J_m2**: "
        "truth 1.3: "
        "## Bootstrap standard errors\n\n2 refits ("
        "| bootstrap error | refits' standard deviation |"
        "(fitted - truth) / bootstrap error")
  string(FIND "${report}" "${expected}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "calibration.md lacks \"${expected}\":\n${report}")
  endif()
endforeach()
file(STRINGS "${OUT}/calibration_fit.csv" rows REGEX "^[0-9]")
list(LENGTH rows n)
if(NOT n EQUAL 12)
  message(FATAL_ERROR "calibration_fit.csv: ${n} data rows, 12 expected (d = 0.5 .. 6 mm)")
endif()
