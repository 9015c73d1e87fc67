# Unit tests of the structure core (no FMI).
find_program(FLEXFLIGHT_CCX_EXECUTABLE ccx)
if(NOT FLEXFLIGHT_CCX_EXECUTABLE)
  set(FLEXFLIGHT_CCX_EXECUTABLE "")
endif()
add_executable(structure_unit_tests fe_modal_tests.cpp modal_file_tests.cpp dynamics_tests.cpp coupling_3d_tests.cpp
  stiffening_tests.cpp spinup_reference_tests.cpp)
target_include_directories(structure_unit_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/calculix)
target_link_libraries(structure_unit_tests PRIVATE flexflight_structure_core GTest::gtest_main)
target_compile_definitions(structure_unit_tests PRIVATE
  FLEXFLIGHT_SHARED_DATA="${FLEXFLIGHT_SHARED_DATA}"
  FLEXFLIGHT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  FLEXFLIGHT_CCX="${FLEXFLIGHT_CCX_EXECUTABLE}")
gtest_discover_tests(structure_unit_tests)
