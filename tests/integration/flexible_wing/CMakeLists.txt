# The flexible-wing example through the master (issue 10): all three FMUs, three algorithms.
if(TARGET aero_package AND TARGET structure_package AND TARGET flight_package)
  add_executable(flexible_wing_tests wing_test.cpp ssp_test.cpp)
  target_link_libraries(flexible_wing_tests PRIVATE flexflight_run GTest::gtest_main)
  target_compile_definitions(flexible_wing_tests PRIVATE FLEXFLIGHT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    FLEXFLIGHT_FMU_DIR="${FLEXFLIGHT_FMU_DIR}")
  add_dependencies(flexible_wing_tests aero_package structure_package flight_package)
  gtest_discover_tests(flexible_wing_tests TEST_PREFIX wing_ DISCOVERY_TIMEOUT 30)
endif()
