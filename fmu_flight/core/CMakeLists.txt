# Flight-mechanics core: 6-DOF rigid body in quasi-coordinates, ARKODE ERK
# integration, air data from the shared ISA atmosphere (common/). No FMI types (the FMU glue is in ../fmu).
add_library(flexflight_flight_core STATIC
  src/integrator.cpp
  src/flight_core.cpp)
target_include_directories(flexflight_flight_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(flexflight_flight_core
  PUBLIC Eigen3::Eigen flexflight_atmosphere
  PRIVATE SUNDIALS::arkode_static SUNDIALS::nvecserial_static)
