# Unit tests of the modal model library (geometry -> body frame mapping; the file reader and
# writer are exercised with FE-made models in ../structure).
add_executable(modal_unit_tests geometry_frame_tests.cpp)
target_link_libraries(modal_unit_tests PRIVATE flexflight_modal GTest::gtest_main)
gtest_discover_tests(modal_unit_tests)
