# Importer: parser, schema + prose rules (one broken XML per rule in data/rules), archive safety,
# and loading real FMUs (test FMUs of tests/fmus, the flight FMU when it is built).
add_executable(importer_tests
  model_description_test.cpp validate_test.cpp archive_test.cpp fmu_slave_test.cpp)
target_link_libraries(importer_tests PRIVATE flexflight_importer PkgConfig::MINIZIP GTest::gtest_main)
target_compile_definitions(importer_tests PRIVATE
  IMPORTER_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
  FLIGHT_XML="${PROJECT_SOURCE_DIR}/modelDescriptions/flight.xml")
foreach(name mass faulty)
  if(TARGET ${name}_package)
    add_dependencies(importer_tests ${name}_package)
    string(TOUPPER ${name} up)
    target_compile_definitions(importer_tests PRIVATE TEST_FMU_${up}="${FLEXFLIGHT_TEST_FMU_DIR}/${name}.fmu")
  endif()
endforeach()
if(TARGET flight_package)
  add_dependencies(importer_tests flight_package)
  target_compile_definitions(importer_tests PRIVATE FLIGHT_FMU="${CMAKE_BINARY_DIR}/fmus/flight.fmu")
endif()
gtest_discover_tests(importer_tests)
