# Structural core: beams, modal analysis (Spectra shift-invert / dense Eigen), mode importers,
# modal dynamics with rigid-flexible coupling (ARKODE ERK, CVODE BDF), and the monolithic
# rigid-flexible solver used as the tests' oracle. No FMI types. The modal model file itself is
# ../../modal (library flexflight_modal, shared with the aero core).
find_package(Spectra 1.0 REQUIRED)
add_library(flexflight_structure_core STATIC
  src/fe_model.cpp
  src/modal_analysis.cpp
  src/geometric_stiffness.cpp
  src/mode_import.cpp
  src/fe_input.cpp
  src/modal_integrals.cpp
  src/elastic_dynamics.cpp
  src/rigid_flexible.cpp
  src/validity.cpp)
target_include_directories(flexflight_structure_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(flexflight_structure_core
  PUBLIC Eigen3::Eigen flexflight_modal
  PRIVATE flexflight_common Spectra::Spectra SUNDIALS::arkode_static SUNDIALS::cvode_static SUNDIALS::nvecserial_static)
