# app: the `stitchsim` command line (thin: parse, dispatch, print).
add_executable(stitchsim main.cc calibrate.cc commands.cc)
target_link_libraries(stitchsim PRIVATE stitchsim_calibration)
target_compile_definitions(stitchsim PRIVATE STITCHSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_sources(stitchsim PRIVATE report.cc)  # stitchsim report
