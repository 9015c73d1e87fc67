# The structure FMU: glue only (physics in ../core). The pendulum modal model (from
# examples/pendulum/pendulum.fe, built by the modes preprocessor) ships as the default resource.
set(pendulum_modal ${CMAKE_CURRENT_BINARY_DIR}/pendulum.modal)
add_custom_command(
  OUTPUT ${pendulum_modal}
  COMMAND flexflight_modes ${PROJECT_SOURCE_DIR}/examples/pendulum/pendulum.fe -o ${pendulum_modal}
  DEPENDS flexflight_modes ${PROJECT_SOURCE_DIR}/examples/pendulum/pendulum.fe
  COMMENT "Modal model of the flexible pendulum (structure FMU resource)")
# The plate-like half wing of examples/plate_wing (the aero FMU's default wing, made once by
# ../CMakeLists.txt) ships too, so that the flexible-wing example (examples/flexible_wing) names
# it model_file = plate_wing.modal.
set(structure_resources ${pendulum_modal} ${FLEXFLIGHT_PLATE_WING_MODAL})
flexflight_add_fmu(NAME structure
  XML ${PROJECT_SOURCE_DIR}/modelDescriptions/structure.xml
  SOURCES structure_fmu.cpp
  LIBRARIES flexflight_structure_core
  RESOURCES ${structure_resources})
add_dependencies(structure_package plate_wing_modal)
