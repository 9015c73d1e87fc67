# The structure FMU: glue only (physics in ../core). The pendulum modal model (from
# examples/pendulum/pendulum.fe, built by the modes preprocessor) ships as the default resource.
set(pendulum_modal ${CMAKE_CURRENT_BINARY_DIR}/pendulum.modal)
add_custom_command(
  OUTPUT ${pendulum_modal}
  COMMAND flexflight_modes ${PROJECT_SOURCE_DIR}/examples/pendulum/pendulum.fe -o ${pendulum_modal}
  DEPENDS flexflight_modes ${PROJECT_SOURCE_DIR}/examples/pendulum/pendulum.fe
  COMMENT "Modal model of the flexible pendulum (structure FMU resource)")
# The plate-like half wing of examples/plate_wing (the aero FMU's default wing) ships too, so
# that the flexible-wing example (examples/flexible_wing) names it model_file = plate_wing.modal.
set(structure_resources ${pendulum_modal})
set(wing_fe ${PROJECT_SOURCE_DIR}/examples/plate_wing/plate_wing.fe)
if(EXISTS ${wing_fe})
  set(wing_modal ${CMAKE_CURRENT_BINARY_DIR}/plate_wing.modal)
  add_custom_command(
    OUTPUT ${wing_modal}
    COMMAND flexflight_modes ${wing_fe} -o ${wing_modal}
    DEPENDS flexflight_modes ${wing_fe}
    COMMENT "Modal model of the plate-like wing (structure FMU resource)")
  list(APPEND structure_resources ${wing_modal})
endif()
flexflight_add_fmu(NAME structure
  XML ${PROJECT_SOURCE_DIR}/modelDescriptions/structure.xml
  SOURCES structure_fmu.cpp
  LIBRARIES flexflight_structure_core
  RESOURCES ${structure_resources})
