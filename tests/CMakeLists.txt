find_package(GTest REQUIRED)
include(GoogleTest)

# stitchsim_add_test(NAME SOURCES ... LABELS ...): one GoogleTest program, its tests discovered
# into ctest with the given labels (unit, verification, slow).
function(stitchsim_add_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LABELS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE stitchsim_verification GTest::gtest_main GTest::gmock)
  gtest_discover_tests(${name} PROPERTIES LABELS "${T_LABELS}" DISCOVERY_TIMEOUT 60)
endfunction()

stitchsim_add_test(core_test
  SOURCES
    core/amplitude_test.cc
    core/axisym_quad_test.cc
    core/axisym_quad_full_test.cc
    core/axisym_run_test.cc
    core/bundle_test.cc
    core/crushable_foam_test.cc
    core/ductile_damage_test.cc
    core/foam_curve_test.cc
    core/hex_mesh_test.cc
    core/hex_run_test.cc
    core/hex_test.cc
    core/truss_test.cc
    core/threads_test.cc
    core/axisym_threads_test.cc
    core/explicit_solver_test.cc
    core/fibre_contact_test.cc
    core/mass_scaling_test.cc
    core/modal_test.cc
    core/needle_surface_test.cc
    core/quasi_static_test.cc
    core/rigid_contact_test.cc
    core/rigid_surface_test.cc
    core/solid_contact_test.cc
    core/surface_contact_test.cc
    core/surface_pass_test.cc
    core/random_scenes_test.cc
    core/stability_guard_test.cc
  LABELS unit)
# The GCC 12 false positive inside Eigen's AVX-512 kernels (see core/CMakeLists.txt), for the
# test that solves element eigenproblems with Eigen.
set_source_files_properties(core/axisym_quad_test.cc core/axisym_quad_full_test.cc core/hex_test.cc
  PROPERTIES
  COMPILE_OPTIONS -Wno-maybe-uninitialized)
stitchsim_add_test(io_test
  SOURCES
    io/scene_reader_test.cc
    io/scene_reader_contact_test.cc
    io/scene_reader_path_test.cc
    io/scene_reader_solid_test.cc
    io/scene_reader_hex_test.cc
    io/run_output_test.cc
    io/material_reader_test.cc
    io/fuzz_test.cc
  LABELS unit)
stitchsim_add_test(verification_test
  SOURCES
    verification/cavity_expansion_test.cc
    verification/oracles_test.cc
    verification/frequency_test.cc
    verification/check_test.cc
    verification/die_scene_test.cc
  LABELS unit)

# The verification suite, one ctest per case, through the same command users run; the cases are
# those registered in verification/cases/cases.def.
set(cases_def ${PROJECT_SOURCE_DIR}/verification/cases/cases.def)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${cases_def})
file(STRINGS ${cases_def} case_lines REGEX "^STITCHSIM_CASE\\(")
foreach(line IN LISTS case_lines)
  string(REGEX REPLACE "^STITCHSIM_CASE\\(([a-z0-9_]+),.*" "\\1" case "${line}")
  add_test(NAME verify.${case} COMMAND stitchsim verify --case ${case})
  set_tests_properties(verify.${case} PROPERTIES LABELS verification)
endforeach()

# The mutation score (tools/mutate): that every mutation still applies to the sources is checked
# on every run; the score itself (a rebuild and the whole suite per mutation, hours) only when
# configured with -DSTITCHSIM_MUTATION_SCORE=ON, under its own label (ctest -L mutate).
add_test(NAME mutate.applies COMMAND ${PROJECT_SOURCE_DIR}/tools/mutate --check)
set_tests_properties(mutate.applies PROPERTIES LABELS unit)
if(STITCHSIM_MUTATION_SCORE)
  add_test(NAME mutate.score COMMAND ${PROJECT_SOURCE_DIR}/tools/mutate)
  set_tests_properties(mutate.score PROPERTIES LABELS mutate TIMEOUT 21600)
endif()

# The command line: exit codes and messages.
add_test(NAME app.help COMMAND stitchsim --help)
add_test(NAME app.unknown_command COMMAND stitchsim frobnicate)
set_tests_properties(app.unknown_command PROPERTIES WILL_FAIL TRUE LABELS unit)
add_test(NAME app.verify_unknown_case COMMAND stitchsim verify --case nope)
set_tests_properties(app.verify_unknown_case PROPERTIES WILL_FAIL TRUE LABELS unit)
add_test(NAME app.run_scene
  COMMAND ${CMAKE_COMMAND} -DSTITCHSIM=$<TARGET_FILE:stitchsim>
          -DSCENE=${PROJECT_SOURCE_DIR}/data/scenes/free_chain_pulse.toml
          -DOUT=${CMAKE_CURRENT_BINARY_DIR}/app_run_out
          -P ${CMAKE_CURRENT_SOURCE_DIR}/app/run_scene_test.cmake)
add_test(NAME app.run_solid_scene
  COMMAND ${CMAKE_COMMAND} -DSTITCHSIM=$<TARGET_FILE:stitchsim>
          -DSCENE=${PROJECT_SOURCE_DIR}/data/scenes/disc_compression_51wf.toml
          -DOUT=${CMAKE_CURRENT_BINARY_DIR}/app_run_solid_out
          "-DFILES=history.csv;summary.json;solid.pvd;vtk/solid_000000.vtu"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/app/run_scene_test.cmake)
add_test(NAME app.modes_refuses_a_solid_scene
  COMMAND stitchsim modes ${PROJECT_SOURCE_DIR}/data/scenes/disc_compression_51wf.toml)
set_tests_properties(app.modes_refuses_a_solid_scene PROPERTIES WILL_FAIL TRUE)
set_tests_properties(app.help app.run_scene app.run_solid_scene app.modes_refuses_a_solid_scene
  PROPERTIES LABELS unit)
# The .vtp, .vtu and .pvd files a run writes, read back with VTK's own readers (python3-vtk9).
add_test(NAME app.vtk_readers
  COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/app/vtk_read_test.py $<TARGET_FILE:stitchsim>
          ${CMAKE_CURRENT_BINARY_DIR}/vtk_read_out ${PROJECT_SOURCE_DIR})
set_tests_properties(app.vtk_readers PROPERTIES LABELS unit)

# The peer-code scripts of bench/peers (not run in CI: they need CalculiX or LAMMPS): their
# options parse, and the LAMMPS script's self-check and inputs hold (K = E A / (2 L0), the
# masses, the velocities, the increment stitchsim takes, the step count), without LAMMPS.
add_test(NAME peers.calculix_help
  COMMAND python3 ${PROJECT_SOURCE_DIR}/bench/peers/calculix.py --help)
add_test(NAME peers.lammps_dry_run
  COMMAND python3 ${PROJECT_SOURCE_DIR}/bench/peers/lammps.py --dry-run --sizes 1000,2000
          --element-steps 1e5 --stitchsim $<TARGET_FILE:stitchsim>
          --work ${CMAKE_CURRENT_BINARY_DIR}/peers_lammps_dry_run)
set_tests_properties(peers.calculix_help peers.lammps_dry_run PROPERTIES LABELS unit)

# The implicit (SUNDIALS) cross-check and the elastic-catenary oracle.
stitchsim_add_test(implicit_test
  SOURCES
    verification/catenary_test.cc
    verification/implicit_bundle_test.cc
    verification/implicit_ida_test.cc
    verification/implicit_test.cc
  LABELS unit)

stitchsim_add_test(calibration_test
  SOURCES
    calibration/damage_fit_test.cc
    calibration/damage_round_trip_test.cc
    calibration/force_curve_test.cc
    calibration/law_fit_test.cc
    calibration/minimize_1d_test.cc
  LABELS unit)
target_link_libraries(calibration_test PRIVATE stitchsim_calibration)
add_test(NAME app.calibrate_law
  COMMAND stitchsim calibrate --data ${PROJECT_SOURCE_DIR}/data/needle/figure_6_18_reconstructed.csv
          --fit law --out ${CMAKE_CURRENT_BINARY_DIR}/calibrate_out)
# Freeing sigma_c of the sharp law makes the fit rank deficient: exit 1, with the reason.
add_test(NAME app.calibrate_rank_deficient_fails
  COMMAND stitchsim calibrate --data ${PROJECT_SOURCE_DIR}/data/needle/figure_6_18_reconstructed.csv
          --fit law --free sigma_c_MPa --out ${CMAKE_CURRENT_BINARY_DIR}/calibrate_out_rd)
set_tests_properties(app.calibrate_rank_deficient_fails PROPERTIES WILL_FAIL TRUE)
add_test(NAME app.calibrate_damage
  COMMAND ${CMAKE_COMMAND} -DSTITCHSIM=$<TARGET_FILE:stitchsim>
          -DSCENE=${PROJECT_SOURCE_DIR}/data/scenes/tiny_needle.toml
          -DOUT=${CMAKE_CURRENT_BINARY_DIR}/calibrate_damage_out
          -P ${CMAKE_CURRENT_SOURCE_DIR}/app/calibrate_damage_test.cmake)
# --scan: an unknown parameter and a count that is not a whole number 1 .. 20 are usage errors,
# found before any simulation runs.
add_test(NAME app.calibrate_scan_unknown_parameter
  COMMAND stitchsim calibrate --data ${PROJECT_SOURCE_DIR}/data/needle/figure_6_18_reconstructed.csv
          --fit damage --scan nope=3 --out ${CMAKE_CURRENT_BINARY_DIR}/calibrate_out_scan)
set_tests_properties(app.calibrate_scan_unknown_parameter PROPERTIES
  PASS_REGULAR_EXPRESSION "--scan: unknown parameter 'nope'; this model has: eps_D")
add_test(NAME app.calibrate_scan_not_whole
  COMMAND stitchsim calibrate --data ${PROJECT_SOURCE_DIR}/data/needle/figure_6_18_reconstructed.csv
          --fit damage --scan eps_D=2.5 --out ${CMAKE_CURRENT_BINARY_DIR}/calibrate_out_scan)
set_tests_properties(app.calibrate_scan_not_whole PROPERTIES
  PASS_REGULAR_EXPRESSION "--scan eps_D: values per parameter, a whole number 1 \\.\\. 20, got 2\\.5")
# The fit's simulations on MPI ranks (mpirun -n 3) against the same fit in process.
find_program(STITCHSIM_MPIRUN NAMES mpirun mpiexec REQUIRED)
add_test(NAME app.calibrate_damage_mpi
  COMMAND ${CMAKE_COMMAND} -DSTITCHSIM=$<TARGET_FILE:stitchsim> -DMPIRUN=${STITCHSIM_MPIRUN}
          -DSCENE=${PROJECT_SOURCE_DIR}/data/scenes/tiny_needle.toml
          -DOUT=${CMAKE_CURRENT_BINARY_DIR}/calibrate_mpi_out
          -P ${CMAKE_CURRENT_SOURCE_DIR}/app/calibrate_mpi_test.cmake)
set_tests_properties(app.calibrate_law app.calibrate_rank_deficient_fails app.calibrate_damage
  app.calibrate_scan_unknown_parameter app.calibrate_scan_not_whole app.calibrate_damage_mpi
  PROPERTIES LABELS unit)

# Every command that writes checks its destination before computing (exit 3 at once).
add_test(NAME app.unwritable_outputs_refused_up_front
  COMMAND ${CMAKE_COMMAND} -DSTITCHSIM=$<TARGET_FILE:stitchsim> -DSOURCE=${PROJECT_SOURCE_DIR}
          -DWORK=${CMAKE_CURRENT_BINARY_DIR}/unwritable_outputs
          -P ${CMAKE_CURRENT_SOURCE_DIR}/app/unwritable_outputs_test.cmake)
set_tests_properties(app.unwritable_outputs_refused_up_front PROPERTIES LABELS unit)

# A run too long for its limit, and a device as its scene, are refused before they start.
add_test(NAME app.run_limits
  COMMAND ${CMAKE_COMMAND} -DSTITCHSIM=$<TARGET_FILE:stitchsim> -DSOURCE=${PROJECT_SOURCE_DIR}
          -DWORK=${CMAKE_CURRENT_BINARY_DIR}/run_limits
          -P ${CMAKE_CURRENT_SOURCE_DIR}/app/run_limits_test.cmake)
set_tests_properties(app.run_limits PROPERTIES LABELS unit)

# SIGINT / SIGTERM end a run with valid outputs and exit 130 / 143.
add_test(NAME app.run_interrupted
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/app/interrupt_test.sh $<TARGET_FILE:stitchsim>
          ${PROJECT_SOURCE_DIR}/data/scenes/needle_71rist.toml
          ${CMAKE_CURRENT_BINARY_DIR}/run_interrupted)
set_tests_properties(app.run_interrupted PROPERTIES LABELS unit)

# A write error during a run stops it at once with exit 3 and complete files.
add_test(NAME app.run_write_error
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/app/write_error_test.sh $<TARGET_FILE:stitchsim>
          ${PROJECT_SOURCE_DIR}/data/scenes/free_chain_pulse.toml
          ${CMAKE_CURRENT_BINARY_DIR}/run_write_error)
set_tests_properties(app.run_write_error PROPERTIES LABELS unit)
add_test(NAME app.raw_bytes_escaped
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/app/raw_bytes_test.sh $<TARGET_FILE:stitchsim>)
set_tests_properties(app.raw_bytes_escaped PROPERTIES LABELS unit)

# Every report at a reduced size (--quick): a report that breaks fails here.
foreach(report verification speed stability convergence mass-scaling speed-vs-error)
  add_test(NAME report.quick.${report}
    COMMAND ${CMAKE_COMMAND} -DSTITCHSIM=$<TARGET_FILE:stitchsim> -DNAME=${report}
            -DOUT=${CMAKE_CURRENT_BINARY_DIR}/report_quick_${report}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/app/report_quick_test.cmake)
  set_tests_properties(report.quick.${report} PROPERTIES LABELS report)
endforeach()

# The hard-case stability suite of the reports: verification/reports/stability.h.
stitchsim_add_test(stability_test
  SOURCES
    verification/stability_test.cc
  LABELS verification)
