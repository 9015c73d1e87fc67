# FMU-level tests of the flight FMU: the fmi2 C functions of flight_model called directly.
add_executable(flight_fmi_tests test_flight_fmi.cpp)
target_link_libraries(flight_fmi_tests PRIVATE flight_model flexflight_flight_core GTest::gtest_main Threads::Threads)
gtest_discover_tests(flight_fmi_tests TEST_PREFIX "flight_fmi." DISCOVERY_TIMEOUT 60)
target_include_directories(flight_fmi_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
