# Structure discipline: FE model, modal basis, modal dynamics (core/, no FMI types) and the FMU glue (fmu/).
add_subdirectory(core)
# The modes preprocessor (flexflight modes MODEL -o FILE) as a stand-alone tool.
add_executable(flexflight_modes tools/flexflight_modes.cpp)
target_link_libraries(flexflight_modes PRIVATE flexflight_structure_core)
# The modal model of the plate-like half wing of examples/plate_wing, made once for both FMUs that
# ship it (the aero FMU's default wall modes, the structure FMU's copy for the flexible-wing
# example): target plate_wing_modal, file FLEXFLIGHT_PLATE_WING_MODAL.
set(FLEXFLIGHT_PLATE_WING_MODAL ${PROJECT_BINARY_DIR}/examples/plate_wing/plate_wing.modal
    CACHE INTERNAL "modal model of examples/plate_wing (build product)")
add_custom_command(
  OUTPUT ${FLEXFLIGHT_PLATE_WING_MODAL}
  # Makefile generators do not create an output's directory (Ninja does).
  COMMAND ${CMAKE_COMMAND} -E make_directory ${PROJECT_BINARY_DIR}/examples/plate_wing
  COMMAND flexflight_modes ${PROJECT_SOURCE_DIR}/examples/plate_wing/plate_wing.fe -o ${FLEXFLIGHT_PLATE_WING_MODAL}
  DEPENDS flexflight_modes ${PROJECT_SOURCE_DIR}/examples/plate_wing/plate_wing.fe
  COMMENT "Modal model of the plate-like wing (aero and structure FMU resource)" VERBATIM)
add_custom_target(plate_wing_modal DEPENDS ${FLEXFLIGHT_PLATE_WING_MODAL})
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/fmu/CMakeLists.txt)
  add_subdirectory(fmu)
endif()
# The flexible-pendulum study behind docs/validation.md (monolithic solver, convergence table).
add_executable(flexflight_pendulum_study tools/pendulum_study.cpp)
target_link_libraries(flexflight_pendulum_study PRIVATE flexflight_structure_core)
