# Finite-volume Euler solver on unstructured (moving-ready) grids: vertex-centred median dual.
add_library(flexflight_aero_core STATIC
  src/topology.cpp
  src/gmsh_reader.cpp
  src/mesh_check.cpp
  src/dual_mesh.cpp
  src/geometry.cpp
  src/flux.cpp
  src/reconstruction.cpp
  src/edge_terms.cpp
  src/boundary.cpp
  src/solver.cpp
  src/lusgs.cpp
  src/time_integration.cpp
  src/loads.cpp
  src/output.cpp)
target_include_directories(flexflight_aero_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_features(flexflight_aero_core PUBLIC cxx_std_17)
# The modal model file and the geometry -> body mapping, shared with the structure core.
target_link_libraries(flexflight_aero_core PUBLIC flexflight_modal flexflight_common)
if(OpenMP_CXX_FOUND)
  target_link_libraries(flexflight_aero_core PUBLIC OpenMP::OpenMP_CXX)
endif()
