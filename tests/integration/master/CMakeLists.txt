# The bundled master end to end: coupling algorithms on in-process slaves, the two-FMU coupled
# oscillator against its analytic solution, a failing FMU through the flexflight binary, and
# (when the flight FMU exists) flight-through-master == flight core run directly.
add_executable(master_integration_tests algorithm_test.cpp master_test.cpp)
target_link_libraries(master_integration_tests PRIVATE flexflight_run GTest::gtest_main)
# mock_slave.hpp
target_include_directories(master_integration_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../../master)
target_compile_definitions(master_integration_tests PRIVATE
  FLEXFLIGHT_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
  FLEXFLIGHT_TEST_FMU_DIR="${FLEXFLIGHT_TEST_FMU_DIR}"
  FLEXFLIGHT_BINARY="$<TARGET_FILE:flexflight>")
add_dependencies(master_integration_tests flexflight mass_package spring_package faulty_package)
gtest_discover_tests(master_integration_tests DISCOVERY_TIMEOUT 30)

# Flight FMU through the master == flight core run directly (needs the flight FMU).
if(TARGET flight_package AND TARGET flexflight_flight_core)
  add_executable(master_flight_tests flight_test.cpp)
  target_link_libraries(master_flight_tests PRIVATE flexflight_run flexflight_flight_core GTest::gtest_main)
  target_compile_definitions(master_flight_tests PRIVATE
    FLEXFLIGHT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    FLEXFLIGHT_FMU_DIR="${FLEXFLIGHT_FMU_DIR}")
  add_dependencies(master_flight_tests flight_package)
  gtest_discover_tests(master_flight_tests DISCOVERY_TIMEOUT 30)
endif()
