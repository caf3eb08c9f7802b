# calibration: Ceres fits (issue 8). For now an interface target in the dependency chain.
add_library(stitchsim_calibration INTERFACE)
target_link_libraries(stitchsim_calibration INTERFACE stitchsim_verification)
