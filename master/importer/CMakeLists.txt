# FMU importer of the master: unzip, modelDescription parsing and validation, dlopen'ed slaves,
# and the `info` / `check` commands.
add_library(flexflight_importer STATIC
  model_description.cpp validate_schema.cpp validate_rules.cpp structured_name.cpp fmu_archive.cpp fmu_slave.cpp slave.cpp commands.cpp)
target_include_directories(flexflight_importer
  PUBLIC ${PROJECT_SOURCE_DIR}/master/include
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/fmi2/include)
target_compile_definitions(flexflight_importer PRIVATE FLEXFLIGHT_SCHEMA_DIR="${PROJECT_SOURCE_DIR}/fmi2/schema")
target_link_libraries(flexflight_importer PUBLIC LibXml2::LibXml2 PkgConfig::MINIZIP ${CMAKE_DL_LIBS} PRIVATE flexflight_xml)
