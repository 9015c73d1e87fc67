# The bundled co-simulation master: importer (FMU unzip/parse/validate/load), scenario reader,
# coupling algorithms and the flexflight CLI. Parts not yet written are skipped.
add_subdirectory(xml)  # private libxml2 helpers of importer and scenario
add_subdirectory(importer)
foreach(d scenario algorithms sweep flutter app)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${d}/CMakeLists.txt)
    add_subdirectory(${d})
  endif()
endforeach()
