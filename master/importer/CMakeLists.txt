# placeholder, being written by the importer engineer
add_library(flexflight_importer INTERFACE)
target_include_directories(flexflight_importer INTERFACE ${PROJECT_SOURCE_DIR}/master/include)
