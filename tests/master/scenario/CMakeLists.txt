# Scenario reader: valid .ssd/.ssv parse, and each malformed case yields one line "<file>:<line>: <what>".
add_executable(scenario_tests scenario_test.cpp)
target_link_libraries(scenario_tests PRIVATE flexflight_scenario GTest::gtest_main)
# mock_slave.hpp (variable descriptions)
target_include_directories(scenario_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
gtest_discover_tests(scenario_tests)
