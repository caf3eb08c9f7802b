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
find_package(nlohmann_json 3.11 REQUIRED)
target_link_libraries(stitchsim_io PUBLIC stitchsim_core tomlplusplus::tomlplusplus
  nlohmann_json::nlohmann_json)
