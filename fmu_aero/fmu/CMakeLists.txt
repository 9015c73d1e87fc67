# The aero FMU: glue only (models in ../core). Default resources, generated at build time: the
# plate-like half wing of examples/plate_wing (Gmsh mesh and the modal model of its beam model),
# so that an importer that sets nothing runs piston theory on a small flexible wing.
find_program(GMSH_EXECUTABLE gmsh REQUIRED)
set(wing ${PROJECT_SOURCE_DIR}/examples/plate_wing)
set(wing_msh ${CMAKE_CURRENT_BINARY_DIR}/plate_wing.msh)
set(wing_modal ${CMAKE_CURRENT_BINARY_DIR}/plate_wing.modal)
add_custom_command(
  OUTPUT ${wing_msh}
  COMMAND ${GMSH_EXECUTABLE} -3 ${wing}/plate_wing.geo -format msh41 -o ${wing_msh} > ${CMAKE_CURRENT_BINARY_DIR}/plate_wing_gmsh.log
  DEPENDS ${wing}/plate_wing.geo
  COMMENT "Mesh of the plate-like wing (aero FMU resource)" VERBATIM)
# The modal model is made once (fmu_structure/CMakeLists.txt, shared with the structure FMU) and
# copied here beside the mesh: this directory is the resources folder of the FMU tests.
add_custom_command(
  OUTPUT ${wing_modal}
  COMMAND ${CMAKE_COMMAND} -E copy ${FLEXFLIGHT_PLATE_WING_MODAL} ${wing_modal}
  DEPENDS ${FLEXFLIGHT_PLATE_WING_MODAL} plate_wing_modal VERBATIM)
flexflight_add_fmu(NAME aero
  XML ${PROJECT_SOURCE_DIR}/modelDescriptions/aero.xml
  SOURCES aero_fmu.cpp
  LIBRARIES flexflight_aero_models
  RESOURCES ${wing_msh} ${wing_modal})
