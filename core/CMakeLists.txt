# core: the explicit solver library; depends on Eigen only.
add_library(stitchsim_core
  base/memory.cc
  base/step_pool.cc
  contact/fibre.cc
  contact/law.cc
  contact/needle_surface.cc
  contact/rigid.cc
  contact/rigid_surface.cc
  contact/solid.cc
  contact/hex_group_faces.cc
  contact/surface.cc
  contact/surface_pass.cc
  elements/axisymmetric/increment.cc
  elements/axisymmetric/mesh.cc
  elements/axisymmetric/quad.cc
  elements/axisymmetric/quad_reduced.cc
  elements/axisymmetric/quad_full.cc
  elements/hex/hex.cc
  elements/hex/hex_full.cc
  elements/hex/hex_reduced.cc
  elements/hex/mesh.cc
  elements/truss.cc
  materials/crushable_foam.cc
  materials/ductile_damage.cc
  materials/foam_curve.cc
  materials/solid_material.cc
  model/bundle.cc
  model/chain_path.cc
  model/model.cc
  model/scene.cc
  solver/explicit_solver.cc
  solver/explicit_solver_inversions.cc
  solver/mass_scaling.cc
  solver/modal.cc
  solver/operator.cc
  solver/quasi_static.cc
)
target_include_directories(stitchsim_core PUBLIC ${PROJECT_SOURCE_DIR})
find_package(Threads REQUIRED)
target_link_libraries(stitchsim_core PUBLIC Eigen3::Eigen Threads::Threads)
# -fno-math-errno: sqrt vectorises without an errno path (errno is never read here).
target_compile_options(stitchsim_core PRIVATE -fopenmp-simd -fno-math-errno)
# GCC 12 reports -Wmaybe-uninitialized inside its own AVX-512 intrinsics when Eigen's AVX-512
# matrix-vector kernels are inlined (-march=native on an AVX-512 machine); a known false positive
# of that compiler, silenced for the files that use Eigen's dense solvers only.
set_source_files_properties(solver/modal.cc PROPERTIES COMPILE_OPTIONS -Wno-maybe-uninitialized)
