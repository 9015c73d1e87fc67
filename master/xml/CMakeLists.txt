# libxml2 helpers shared by the importer and the scenario reader (private: link PRIVATE, the
# header stays out of master/include).
add_library(flexflight_xml STATIC xml.cpp)
target_include_directories(flexflight_xml
  PUBLIC ${PROJECT_SOURCE_DIR}/master ${PROJECT_SOURCE_DIR}/master/include)
target_link_libraries(flexflight_xml PUBLIC LibXml2::LibXml2)
