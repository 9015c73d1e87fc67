# FMI 2.0 boundary: C API headers (written from the standard) and the slave framework.
# The framework is compiled once, as objects that go into each FMU's <name>_model archive
# (flexflight_add_fmu): they call that FMU's generated modelInfo() and createModel(), which the
# same archive defines.
add_library(flexflight_fmi2 INTERFACE)
target_include_directories(flexflight_fmi2 INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(flexflight_fmi2 INTERFACE flexflight_common)
add_library(flexflight_fmi2_objects OBJECT src/fmi2_functions.cpp src/fmu_state.cpp src/model.cpp)
target_link_libraries(flexflight_fmi2_objects PRIVATE flexflight_fmi2)
set_target_properties(flexflight_fmi2_objects PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
