# io: scene files (TOML) in, run outputs (CSV, JSON, VTK) out.
add_library(stitchsim_io
  json.cc
  material_reader.cc
  plot.cc
  run_checks.cc
  run_output.cc
  scene_reader.cc
  scene_reader_contact.cc
  scene_reader_solid.cc
  toml_table.cc
)
target_link_libraries(stitchsim_io PUBLIC stitchsim_core tomlplusplus::tomlplusplus)
