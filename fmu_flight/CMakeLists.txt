# Flight discipline: the core library (no FMI) and the flight FMU (FMI glue only).
add_subdirectory(core)
flexflight_add_fmu(NAME flight
  XML ${PROJECT_SOURCE_DIR}/modelDescriptions/flight.xml
  SOURCES fmu/flight_fmu.cpp
  LIBRARIES flexflight_flight_core
  DOCUMENTATION fmu/index.html)
