# scenes: the project's benchmark scenes built in code (the die, the die with a fibre bundle, the
# needle in a foam disc); depends on core only, so that benchmarks can use them without the
# verification layer.
add_library(stitchsim_scenes
  die.cc
  die_bundle.cc
  needle.cc
)
target_link_libraries(stitchsim_scenes PUBLIC stitchsim_core)
