# Finite-volume Euler solver on unstructured (moving-ready) grids: vertex-centred median dual.
add_library(flexflight_aero_core STATIC
  src/topology.cpp
  src/gmsh_reader.cpp
  src/mesh_check.cpp
  src/dual_mesh.cpp
  src/dual_metrics.cpp
  src/sharp_edges.cpp
  src/geometry.cpp
  src/flux.cpp
  src/reconstruction.cpp
  src/edge_terms.cpp
  src/boundary.cpp
  src/solver.cpp
  src/lusgs.cpp
  src/block_matrix.cpp
  src/block_ilu.cpp
  src/fgmres.cpp
  src/jacobian.cpp
  src/block_implicit.cpp
  src/time_integration.cpp
  src/loads.cpp
  src/output.cpp
  src/deformation.cpp
  src/control_surface.cpp
  src/mesh_quality.cpp
  src/spline_transfer.cpp)
target_include_directories(flexflight_aero_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_features(flexflight_aero_core PUBLIC cxx_std_17)
# The modal model file and the geometry -> body mapping, shared with the structure core.
target_link_libraries(flexflight_aero_core PUBLIC flexflight_modal flexflight_common Eigen3::Eigen)
# Mesh deformation factors its spring stiffness with CHOLMOD. Debian's libcholmod.a is not PIC,
# so the shared libcholmod.so is linked; the aero FMU gets it (and its SuiteSparse/BLAS
# dependencies) copied beside its .so by cmake/PackageFMU.cmake.
if(NOT TARGET SuiteSparse::cholmod)
  message(FATAL_ERROR "CHOLMOD (libsuitesparse-dev) not found: run scripts/install-deps.sh")
endif()
target_link_libraries(flexflight_aero_core PRIVATE SuiteSparse::cholmod)
if(OpenMP_CXX_FOUND)
  target_link_libraries(flexflight_aero_core PUBLIC OpenMP::OpenMP_CXX)
endif()

# The aero models behind the aero FMU (no FMI): the wall surface (body axes, mode shapes,
# control surfaces), one loads summary, piston theory and the Euler model on the solver above.
# The modal model file and its geometry -> body mapping come from flexflight_modal.
add_library(flexflight_aero_models STATIC
  src/wall.cpp
  src/wall_loads.cpp
  src/aero_model.cpp
  src/piston.cpp
  src/euler_model.cpp)
target_link_libraries(flexflight_aero_models
  PUBLIC flexflight_aero_core flexflight_common Eigen3::Eigen
  PRIVATE flexflight_atmosphere)
