# The modal model file (reader, writer) and the geometry -> body frame mapping: one source for
# nodes, masses and mode shapes, used by the structure and aero cores. No FMI types.
add_library(flexflight_modal STATIC
  src/modal_model.cpp
  src/geometry_frame.cpp)
target_include_directories(flexflight_modal PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(flexflight_modal PUBLIC Eigen3::Eigen flexflight_common)
