# Header-only pieces shared by both sides of the FMI boundary (no FMI in them).
add_library(flexflight_common INTERFACE)
target_include_directories(flexflight_common INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
