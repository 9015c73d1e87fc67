# Pieces free of FMI that several libraries use: header-only (byte streams, error kinds) and the
# ISA 1976 atmosphere (flight core and aero core).
add_library(flexflight_common INTERFACE)
target_include_directories(flexflight_common INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
add_library(flexflight_atmosphere STATIC src/atmosphere.cpp)
target_include_directories(flexflight_atmosphere PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_features(flexflight_atmosphere PUBLIC cxx_std_17)
