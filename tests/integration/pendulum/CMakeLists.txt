# The flexible pendulum through the bundled master (issue 5): examples/pendulum/pendulum.ssd, the
# flight FMU in hinge mode + the structure FMU, implicit coupling, against the monolithic
# rigid-flexible oracle of fmu_structure/core run in the test (same modes, same step).
if(TARGET flight_package AND TARGET structure_package AND TARGET flexflight_structure_core)
  add_executable(pendulum_master_tests pendulum_test.cpp pendulum_reference_test.cpp)
  target_include_directories(pendulum_master_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/calculix)
  target_link_libraries(pendulum_master_tests PRIVATE flexflight_run flexflight_structure_core flexflight_flight_core
    GTest::gtest_main)
  target_compile_definitions(pendulum_master_tests PRIVATE
    FLEXFLIGHT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    FLEXFLIGHT_FMU_DIR="${FLEXFLIGHT_FMU_DIR}"
    FLEXFLIGHT_PENDULUM_MODAL="${CMAKE_BINARY_DIR}/fmu_structure/fmu/pendulum.modal")
  add_dependencies(pendulum_master_tests flight_package structure_package)
  gtest_discover_tests(pendulum_master_tests TEST_PREFIX pendulum_ DISCOVERY_TIMEOUT 30)
endif()
