# The slave framework's conformance tests, on the probe test FMU.
flexflight_add_fmu(NAME probe XML ${CMAKE_CURRENT_SOURCE_DIR}/probe.xml SOURCES probe_model.cpp
                   OUTPUT_DIR ${CMAKE_BINARY_DIR}/test-fmus)
add_executable(fmi2_framework_tests framework_tests.cpp)
target_link_libraries(fmi2_framework_tests PRIVATE probe_model GTest::gtest_main Threads::Threads)
gtest_discover_tests(fmi2_framework_tests)
target_include_directories(fmi2_framework_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
