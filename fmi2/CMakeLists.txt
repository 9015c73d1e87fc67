# FMI 2.0 boundary: C API headers (written from the standard) and the slave framework.
add_library(flexflight_fmi2 STATIC src/fmi2_functions.cpp src/model.cpp)
target_include_directories(flexflight_fmi2 PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
set_target_properties(flexflight_fmi2 PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
# Schema of the FMI 2.0 standard, copied into the project so that `flexflight check` works
# without ../shared.
