# SSP 1.0 scenario reader (.ssd/.ssv) of the bundled master.
add_library(flexflight_scenario STATIC scenario.cpp validate.cpp ssp_archive.cpp)
target_include_directories(flexflight_scenario PUBLIC ${PROJECT_SOURCE_DIR}/master/include)
target_link_libraries(flexflight_scenario PUBLIC flexflight_importer flexflight_common PRIVATE flexflight_xml LibXml2::LibXml2)
