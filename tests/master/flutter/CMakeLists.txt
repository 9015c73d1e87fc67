# Flutter boundary and parameter sweeps: damping estimation on synthetic signals, the typical
# section test FMU (tests/fmus/typical_section.*) and its flutter speed found by the driver
# against the eigenvalue reference, `flexflight sweep` on a grid of the mass test FMU.
flexflight_add_fmu(NAME typical_section
  XML ${PROJECT_SOURCE_DIR}/tests/fmus/typical_section.xml
  SOURCES ${PROJECT_SOURCE_DIR}/tests/fmus/typical_section.cpp
  OUTPUT_DIR ${FLEXFLIGHT_TEST_FMU_DIR})

add_executable(damping_tests damping_test.cpp)
target_link_libraries(damping_tests PRIVATE flexflight_damping GTest::gtest_main)
gtest_discover_tests(damping_tests DISCOVERY_TIMEOUT 30)

add_executable(flutter_tests flutter_test.cpp sweep_test.cpp)
target_link_libraries(flutter_tests PRIVATE flexflight_flutter flexflight_sweep Eigen3::Eigen GTest::gtest_main)
target_compile_definitions(flutter_tests PRIVATE
  FLEXFLIGHT_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
  FLEXFLIGHT_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples"
  FLEXFLIGHT_TEST_FMU_DIR="${FLEXFLIGHT_TEST_FMU_DIR}"
  FLEXFLIGHT_BINARY="$<TARGET_FILE:flexflight>")
add_dependencies(flutter_tests flexflight typical_section_package mass_package)
gtest_discover_tests(flutter_tests DISCOVERY_TIMEOUT 30)
