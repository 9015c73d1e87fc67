# Structure discipline: FE model, modal basis, modal dynamics (core/, no FMI types) and the FMU glue (fmu/).
add_subdirectory(core)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/fmu/CMakeLists.txt)
  add_subdirectory(fmu)
endif()
