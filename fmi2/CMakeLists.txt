# FMI 2.0 boundary: C API headers (written from the standard) and the slave framework.
# The framework's sources are compiled into each FMU's <name>_model library (flexflight_add_fmu),
# because they call that FMU's generated modelInfo() and createModel().
add_library(flexflight_fmi2 INTERFACE)
target_include_directories(flexflight_fmi2 INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
set(FLEXFLIGHT_FMI2_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/src/fmi2_functions.cpp ${CMAKE_CURRENT_SOURCE_DIR}/src/model.cpp
    CACHE INTERNAL "slave framework sources")
