# app: the `stitchsim` command line (thin: parse, dispatch, print).
add_executable(stitchsim main.cc calibrate.cc commands.cc)
find_package(CLI11 2.1 REQUIRED)
target_link_libraries(stitchsim PRIVATE stitchsim_calibration CLI11::CLI11)
target_compile_definitions(stitchsim PRIVATE STITCHSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  STITCHSIM_BENCH_DIR="${PROJECT_BINARY_DIR}/bench")  # the speed report runs the benchmarks
target_sources(stitchsim PRIVATE report.cc)  # stitchsim report
