# Structure discipline: FE model, modal basis, modal dynamics (core/, no FMI types) and the FMU glue (fmu/).
add_subdirectory(core)
# The modes preprocessor (flexflight modes MODEL -o FILE) as a stand-alone tool.
add_executable(flexflight_modes tools/flexflight_modes.cpp)
target_link_libraries(flexflight_modes PRIVATE flexflight_structure_core)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/fmu/CMakeLists.txt)
  add_subdirectory(fmu)
endif()
# The flexible-pendulum study behind docs/validation.md (monolithic solver, convergence table).
add_executable(flexflight_pendulum_study tools/pendulum_study.cpp)
target_link_libraries(flexflight_pendulum_study PRIVATE flexflight_structure_core)
