# core: the explicit solver library; depends on Eigen only.
add_library(stitchsim_core
  axisym_increment.cc
  axisym_mesh.cc
  axisym_quad.cc
  axisym_quad_full.cc
  bundle.cc
  chain_path.cc
  contact_law.cc
  crushable_foam.cc
  ductile_damage.cc
  explicit_solver.cc
  fibre_contact.cc
  foam_curve.cc
  mass_scaling.cc
  modal.cc
  memory.cc
  model.cc
  needle_surface.cc
  operator.cc
  quasi_static.cc
  rigid_contact.cc
  rigid_surface.cc
  scene.cc
  solid_contact.cc
  solid_material.cc
  truss.cc
)
target_include_directories(stitchsim_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(stitchsim_core PUBLIC Eigen3::Eigen)
# -fno-math-errno: sqrt vectorises without an errno path (errno is never read here).
target_compile_options(stitchsim_core PRIVATE -fopenmp-simd -fno-math-errno)
# GCC 12 reports -Wmaybe-uninitialized inside its own AVX-512 intrinsics when Eigen's AVX-512
# matrix-vector kernels are inlined (-march=native on an AVX-512 machine); a known false positive
# of that compiler, silenced for the files that use Eigen's dense solvers only.
set_source_files_properties(modal.cc PROPERTIES COMPILE_OPTIONS -Wno-maybe-uninitialized)
