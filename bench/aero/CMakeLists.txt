# Aero core benchmark driver (timed, not a test). bench/aero/run_bench.sh generates the meshes
# with gmsh and runs it; results go to docs/benchmarks.md by hand.
add_executable(aero_bench aero_bench.cpp)
target_link_libraries(aero_bench PRIVATE flexflight_aero_core)
# Peer case ../shared/bench/diamond-wing-m2 (steady M 2 diamond wing vs rhoCentralFoam): run_diamond.sh.
add_executable(aero_diamond_wing diamond_wing.cpp)
target_link_libraries(aero_diamond_wing PRIVATE flexflight_aero_core)
# Bitwise fingerprint of the core's results (refactorings: same lines before and after).
add_executable(aero_fingerprint aero_fingerprint.cpp)
target_link_libraries(aero_fingerprint PRIVATE flexflight_aero_core)
# Moving-grid geometry per physical step (deformation, quality, spline transfer) against the
# flow step on the same mesh: run_motion_bench.sh (Google Benchmark).
add_executable(bench_motion bench_motion.cpp)
target_link_libraries(bench_motion PRIVATE flexflight_aero_core benchmark::benchmark)
# Block-implicit solver vs LU-SGS on the AGARD 445.6 wing (steady, dual time, memory): run_implicit.sh.
add_executable(aero_implicit_bench implicit_bench.cpp)
target_link_libraries(aero_implicit_bench PRIVATE flexflight_aero_core)
