# Parameter variation: scenario variants with overridden parameters, `flexflight sweep` (a grid of
# runs as parallel child processes of the flexflight binary, one collected table).
add_library(flexflight_sweep STATIC variant.cpp sweep.cpp)
target_include_directories(flexflight_sweep PUBLIC ${PROJECT_SOURCE_DIR}/master/include)
target_link_libraries(flexflight_sweep PUBLIC flexflight_scenario flexflight_importer flexflight_algorithms PRIVATE LibXml2::LibXml2)
