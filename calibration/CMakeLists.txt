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
  mpi_farm.cc
  synthesize.cc
)
target_link_libraries(stitchsim_calibration PUBLIC stitchsim_verification Ceres::ceres)
# MPI (Debian's Open MPI): `mpirun -n P stitchsim calibrate ...` runs the fit's simulations on
# the ranks (calibration/mpi_farm.h).
find_package(MPI REQUIRED COMPONENTS CXX)
target_link_libraries(stitchsim_calibration PUBLIC MPI::MPI_CXX)
target_compile_definitions(stitchsim_calibration PRIVATE STITCHSIM_HAVE_MPI)
