# Master overhead (timed driver, not a test): wall time per macro step and per connection with
# cheap test FMUs, explicit and implicit; compare_fmpy.py times FMPy's simulate of the same FMU
# beside `flexflight run` when FMPy is available (it is not a dependency).
add_executable(bench_master bench_master.cpp)
target_link_libraries(bench_master PRIVATE flexflight_run)
target_include_directories(bench_master PRIVATE ${PROJECT_SOURCE_DIR}/tests/master/coupling)
target_compile_definitions(bench_master PRIVATE FLEXFLIGHT_TEST_FMU_DIR="${FLEXFLIGHT_TEST_FMU_DIR}")
add_dependencies(bench_master rigid_a_package rigid_b_package)
