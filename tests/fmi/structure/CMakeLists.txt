# The structure FMU through the FMI API (white box: links structure_model).
add_executable(structure_fmu_tests structure_fmu_tests.cpp)
target_link_libraries(structure_fmu_tests PRIVATE structure_model flexflight_structure_core GTest::gtest_main)
target_compile_definitions(structure_fmu_tests PRIVATE
  FLEXFLIGHT_STRUCTURE_RESOURCES="${CMAKE_BINARY_DIR}/fmu_structure/fmu"
  FLEXFLIGHT_SHARED_DATA="${FLEXFLIGHT_SHARED_DATA}")
# The default model file is a build product of the structure FMU.
add_dependencies(structure_fmu_tests structure_package)
gtest_discover_tests(structure_fmu_tests)
target_include_directories(structure_fmu_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
