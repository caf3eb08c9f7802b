# calibration: Ceres fits of the needle laws and of the foam damage parameters.
find_package(Ceres 2.1 REQUIRED)
add_library(stitchsim_calibration
  force_curve.cc
  damage_fit.cc
  damage_report.cc
  law_fit.cc
  report.cc
  least_squares.cc
  minimize_1d.cc
  synthesize.cc
)
target_link_libraries(stitchsim_calibration PUBLIC stitchsim_verification Ceres::ceres)
