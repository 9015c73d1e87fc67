# Unit tests of the flight core (no FMI): closed-form motions, conservation laws, ISA, dof modes.
add_executable(flight_unit_tests
  test_atmosphere.cpp
  test_free_body.cpp
  test_dof_modes.cpp)
target_link_libraries(flight_unit_tests PRIVATE flexflight_flight_core GTest::gtest_main)
target_compile_definitions(flight_unit_tests PRIVATE FLEXFLIGHT_SHARED_DATA="${FLEXFLIGHT_SHARED_DATA}")
gtest_discover_tests(flight_unit_tests TEST_PREFIX "flight_unit." DISCOVERY_TIMEOUT 60)
