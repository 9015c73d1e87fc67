# Structure benchmarks (Google Benchmark; timed, not tests): modal analysis of a 2000-element
# free-free beam (20 modes), one elastic step of 20 modes with 10 RK4 sub-steps, and one
# fmi2DoStep of the structure FMU (16 modes). Numbers go to docs/benchmarks.md.
add_executable(bench_structure_core bench_structure_core.cpp)
target_link_libraries(bench_structure_core PRIVATE flexflight_structure_core benchmark::benchmark)
add_executable(bench_structure_fmu bench_structure_fmu.cpp)
target_link_libraries(bench_structure_fmu PRIVATE structure_model flexflight_structure_core benchmark::benchmark)
target_compile_definitions(bench_structure_fmu PRIVATE FLEXFLIGHT_STRUCTURE_RESOURCES="${CMAKE_BINARY_DIR}/fmu_structure/fmu")
add_dependencies(bench_structure_fmu structure_package)
