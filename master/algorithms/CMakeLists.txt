# Coupling algorithms, time loop and result files of the bundled master (sees only the Slave interface).
add_library(flexflight_algorithms STATIC system.cpp results.cpp result_table.cpp simulate.cpp coupling.cpp coupling_settings.cpp checkpoint.cpp)
target_include_directories(flexflight_algorithms PUBLIC ${PROJECT_SOURCE_DIR}/master/include)
target_link_libraries(flexflight_algorithms PUBLIC Threads::Threads)
target_link_libraries(flexflight_algorithms PUBLIC flexflight_common)
