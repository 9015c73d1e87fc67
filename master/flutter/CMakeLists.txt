# Flutter boundary: damping estimation (flexflight_damping: matrix pencil, logarithmic decrement;
# signal processing only, no FMI) and the `flexflight flutter` driver (flexflight_flutter: runs
# scenario variants through the run command's library function).
add_library(flexflight_damping STATIC damping.cpp)
target_include_directories(flexflight_damping PUBLIC ${PROJECT_SOURCE_DIR}/master/include)
target_link_libraries(flexflight_damping PUBLIC Eigen3::Eigen)

add_library(flexflight_flutter STATIC flutter.cpp)
target_link_libraries(flexflight_flutter PUBLIC flexflight_damping flexflight_sweep flexflight_run)
target_compile_definitions(flexflight_flutter PRIVATE FLEXFLIGHT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
