# verification: oracles (header-only closed forms), signal analysis (GSL), the cases and the
# suite that `stitchsim verify` runs.
add_library(stitchsim_verification
  cases/bar_wave.cc
  cases/bundle.cc
  cases/cavity.cc
  cases/cavity_friction.cc
  cases/cavity_strip.cc
  cases/capstan.cc
  cases/energy_balance.cc
  cases/foam.cc
  cases/foam_hex.cc
  cases/denting.cc
  cases/disc_3d.cc
  cases/foam_modes.cc
  cases/foam_points.cc
  cases/fig_5_16.cc
  cases/locking.cc
  cases/needle.cc
  cases/pull_speed.cc
  cases/table_5_6.cc
  check.cc
  needle_sim.cc
  oracles/cavity_expansion.cc
  oracles/polygon_wrap.cc
  reports/convergence.cc
  reports/mass_scaling_study.cc
  reports/needle_runs.cc
  reports/report_util.cc
  reports/speed_report.cc
  reports/speed_vs_error.cc
  reports/speed_vs_error_foam.cc
  reports/speed_vs_error_yarn.cc
  reports/stability.cc
  reports/stability_cases.cc
  reports/verification_report.cc
  signal/frequency.cc
  suite.cc
  support/common.cc
  time_domain.cc
)
target_link_libraries(stitchsim_verification PUBLIC stitchsim_io stitchsim_scenes GSL::gsl)
target_compile_definitions(stitchsim_verification PRIVATE
  STITCHSIM_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
# See core/CMakeLists.txt: GCC 12's false positive in Eigen's AVX-512 kernels.
set_source_files_properties(signal/frequency.cc PROPERTIES COMPILE_OPTIONS -Wno-maybe-uninitialized)

# The implicit cross-check: the same Model solved by SUNDIALS (verification/implicit/).
find_package(SUNDIALS 6.4 REQUIRED CONFIG COMPONENTS kinsol ida nvecserial sunmatrixband sunlinsolband)
target_sources(stitchsim_verification PRIVATE
  cases/implicit.cc
  cases/implicit_bundle.cc
  cases/implicit_ida.cc
  cases/implicit_ida_disc.cc
  cases/implicit_locking.cc
  cases/implicit_needle.cc
  cases/contact_laws.cc
  implicit/ida_quasistatic.cc
  implicit/kinsol_static.cc
  implicit/scenes.cc
  implicit/static_problem.cc
  support/locking_edge.cc
)
target_link_libraries(stitchsim_verification PUBLIC
  SUNDIALS::kinsol SUNDIALS::ida SUNDIALS::nvecserial SUNDIALS::sunmatrixband SUNDIALS::sunlinsolband)
