# Part 2's pitching section (tests/unit/aero/test_pitching.cpp: 3 % biconvex at M 2, 0.5 deg)
# through the master: flight.fmu in forced_pitch drives aero.fmu (Euler) by its attitude and
# position outputs, against the same run of the core directly. A coarse mesh of the same .geo
# keeps it at seconds.
find_program(GMSH_EXECUTABLE gmsh)
if(TARGET aero_package AND TARGET flight_package AND GMSH_EXECUTABLE)
  set(pitch_mesh ${CMAKE_CURRENT_BINARY_DIR}/airfoil_coarse.msh)
  add_custom_command(OUTPUT ${pitch_mesh}
    COMMAND ${GMSH_EXECUTABLE} -3 ${PROJECT_SOURCE_DIR}/tests/unit/aero/geo/airfoil.geo -format msh41
            -setnumber ha 0.04 -setnumber hf 0.16 -o ${pitch_mesh} > ${pitch_mesh}.log
    DEPENDS ${PROJECT_SOURCE_DIR}/tests/unit/aero/geo/airfoil.geo VERBATIM)
  add_custom_target(pitching_mesh DEPENDS ${pitch_mesh})
  add_executable(pitching_tests pitching_test.cpp)
  target_link_libraries(pitching_tests PRIVATE flexflight_run flexflight_aero_core GTest::gtest_main)
  target_compile_definitions(pitching_tests PRIVATE PITCH_MESH="${pitch_mesh}" FLEXFLIGHT_FMU_DIR="${FLEXFLIGHT_FMU_DIR}")
  add_dependencies(pitching_tests pitching_mesh aero_package flight_package)
  gtest_discover_tests(pitching_tests TEST_PREFIX pitching_ DISCOVERY_TIMEOUT 30)
endif()
