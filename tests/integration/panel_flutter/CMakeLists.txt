# 2D panel flutter (issue 10): the standalone modal Galerkin on the FE strip's modes, and the
# flutter driver on structure.fmu + aero.fmu (piston theory) against it. The modal model
# (flexflight_modes) and the aero mesh (gmsh) are made from panel.fe and panel.geo at build time.
find_program(GMSH_EXECUTABLE gmsh)
set(panel_modal ${CMAKE_CURRENT_BINARY_DIR}/panel.modal)
set(panel_mesh ${CMAKE_CURRENT_BINARY_DIR}/panel.msh)
add_custom_command(OUTPUT ${panel_modal}
  COMMAND flexflight_modes ${CMAKE_CURRENT_SOURCE_DIR}/panel.fe -o ${panel_modal}
  DEPENDS flexflight_modes ${CMAKE_CURRENT_SOURCE_DIR}/panel.fe VERBATIM)
set(panel_inputs ${panel_modal})
if(GMSH_EXECUTABLE)
  add_custom_command(OUTPUT ${panel_mesh}
    COMMAND ${GMSH_EXECUTABLE} -3 ${CMAKE_CURRENT_SOURCE_DIR}/panel.geo -format msh41 -o ${panel_mesh} > ${panel_mesh}.log
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/panel.geo VERBATIM)
  list(APPEND panel_inputs ${panel_mesh})
endif()
add_custom_target(panel_flutter_inputs DEPENDS ${panel_inputs})

add_executable(panel_flutter_tests panel_flutter_test.cpp)
target_link_libraries(panel_flutter_tests PRIVATE flexflight_structure_core GTest::gtest_main)
target_compile_definitions(panel_flutter_tests PRIVATE PANEL_FE="${CMAKE_CURRENT_SOURCE_DIR}/panel.fe")
add_dependencies(panel_flutter_tests panel_flutter_inputs)
if(TARGET aero_package AND TARGET structure_package AND GMSH_EXECUTABLE)
  target_link_libraries(panel_flutter_tests PRIVATE flexflight_flutter)
  target_compile_definitions(panel_flutter_tests PRIVATE PANEL_AERO_FMU PANEL_MODAL="${panel_modal}"
    PANEL_MESH="${panel_mesh}" PANEL_FMU_DIR="${FLEXFLIGHT_FMU_DIR}")
  add_dependencies(panel_flutter_tests aero_package structure_package)
endif()
gtest_discover_tests(panel_flutter_tests TEST_PREFIX panel_ DISCOVERY_TIMEOUT 30)
