# bench: Google Benchmark kernels (not part of ctest; speed is measured here, not in tests).
find_package(benchmark REQUIRED)
add_executable(bench_truss bench_truss.cc)
target_link_libraries(bench_truss PRIVATE stitchsim_core benchmark::benchmark)
add_executable(bench_contact bench_contact.cc)
target_link_libraries(bench_contact PRIVATE stitchsim_core benchmark::benchmark benchmark::benchmark_main)
add_executable(bench_bundle bench_bundle.cc)
target_link_libraries(bench_bundle PRIVATE stitchsim_verification benchmark::benchmark)
