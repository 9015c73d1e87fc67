# The coupling engine: mock slaves (extrapolation, acceleration, refusal, reports, checkpoint
# files) and the rigidly coupled two-FMU system (rigid_a + rigid_b) in-process, also with the
# adaptive step control (coupling_tests);
# checkpoint/SIGKILL/resume and the crash report through the flexflight binary
# (coupling_binary_tests).
add_executable(coupling_tests engine_test.cpp rigid_test.cpp adaptive_test.cpp)
target_link_libraries(coupling_tests PRIVATE flexflight_run GTest::gtest_main)
# mock_slave.hpp (tests/master) for the mock slaves; rk4.hpp (tests/fmus): rigid_test replicates
# rigid_a's step with the FMU's own integrator.
target_include_directories(coupling_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/.. ${CMAKE_CURRENT_SOURCE_DIR}/../../fmus)
target_compile_definitions(coupling_tests PRIVATE FLEXFLIGHT_TEST_FMU_DIR="${FLEXFLIGHT_TEST_FMU_DIR}")
add_dependencies(coupling_tests rigid_a_package rigid_b_package picky_package)
gtest_discover_tests(coupling_tests DISCOVERY_TIMEOUT 30)

add_executable(coupling_binary_tests binary_test.cpp)
target_link_libraries(coupling_binary_tests PRIVATE flexflight_run GTest::gtest_main)
target_compile_definitions(coupling_binary_tests PRIVATE
  FLEXFLIGHT_TEST_FMU_DIR="${FLEXFLIGHT_TEST_FMU_DIR}"
  FLEXFLIGHT_BINARY="$<TARGET_FILE:flexflight>")
add_dependencies(coupling_binary_tests flexflight rigid_a_package rigid_b_package crashy_package mass_package)
gtest_discover_tests(coupling_binary_tests DISCOVERY_TIMEOUT 30)

# The .npy result format through the flexflight binary (round trip against the CSV, numpy.load
# if /usr/bin/python3 has numpy, checkpoint/SIGKILL/resume, crash, String columns refused).
add_executable(coupling_npy_tests npy_test.cpp)
target_link_libraries(coupling_npy_tests PRIVATE flexflight_run GTest::gtest_main)
target_compile_definitions(coupling_npy_tests PRIVATE
  FLEXFLIGHT_TEST_FMU_DIR="${FLEXFLIGHT_TEST_FMU_DIR}"
  FLEXFLIGHT_BINARY="$<TARGET_FILE:flexflight>")
add_dependencies(coupling_npy_tests flexflight rigid_a_package rigid_b_package crashy_package mass_package)
if(TARGET structure_package)
  # its String parameter `integrator` as a result column
  target_compile_definitions(coupling_npy_tests PRIVATE FLEXFLIGHT_STRUCTURE_FMU="${FLEXFLIGHT_FMU_DIR}/structure.fmu")
  add_dependencies(coupling_npy_tests structure_package)
endif()
gtest_discover_tests(coupling_npy_tests DISCOVERY_TIMEOUT 30)
