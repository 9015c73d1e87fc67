# Cost of the aero FMU's doStep (piston and Euler) and the Euler model's FMU overhead against the
# core's own physical step (timed driver; results in docs/benchmarks.md).
add_executable(bench_aero_fmu bench_aero_fmu.cpp)
target_link_libraries(bench_aero_fmu PRIVATE aero_model flexflight_aero_models)
target_compile_definitions(bench_aero_fmu PRIVATE FLEXFLIGHT_AERO_RESOURCES="${CMAKE_BINARY_DIR}/fmu_aero/fmu")
add_dependencies(bench_aero_fmu aero_package)
