# app: the `stitchsim` command line (thin: parse, dispatch, print).
add_executable(stitchsim main.cc commands.cc)
target_link_libraries(stitchsim PRIVATE stitchsim_calibration)
