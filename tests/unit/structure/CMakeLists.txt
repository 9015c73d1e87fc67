# Unit tests of the structure core (no FMI).
add_executable(structure_unit_tests fe_modal_tests.cpp)
target_link_libraries(structure_unit_tests PRIVATE flexflight_structure_core GTest::gtest_main)
gtest_discover_tests(structure_unit_tests)
