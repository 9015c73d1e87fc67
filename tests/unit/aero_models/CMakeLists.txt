# The aero models (fmu_aero/core: wall, loads, piston theory) against closed-form results.
add_executable(aero_model_tests test_piston.cpp test_wall.cpp)
target_link_libraries(aero_model_tests PRIVATE flexflight_aero_models flexflight_modal GTest::gtest_main)
gtest_discover_tests(aero_model_tests TEST_PREFIX "aero_models." DISCOVERY_TIMEOUT 60)
