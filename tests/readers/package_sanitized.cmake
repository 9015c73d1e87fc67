# Packages the sanitized shared object SO with cmake/PackageFMU.cmake (script PACKAGE) in WORK
# and checks that the FMU holds no sanitizer runtime and that packaging warned about it.
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
execute_process(
  COMMAND ${CMAKE_COMMAND} -DSTAGE=${WORK}/stage -DXML=${XML} -DSO=${SO} -DRESOURCES= -DDOC=
          -DFMU=${WORK}/sanitized.fmu -DNAME=sanitized -P ${PACKAGE}
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "packaging failed (${rc}): ${out}${err}")
endif()
if(NOT err MATCHES "built with sanitizers \\(libasan")
  message(FATAL_ERROR "no warning about the sanitizer runtimes: ${out}${err}")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -E tar tf ${WORK}/sanitized.fmu OUTPUT_VARIABLE entries RESULT_VARIABLE rc)
if(NOT rc EQUAL 0 OR NOT entries MATCHES "binaries/linux64/")
  message(FATAL_ERROR "cannot list ${WORK}/sanitized.fmu: ${entries}")
endif()
if(entries MATCHES "lib(asan|ubsan)")
  message(FATAL_ERROR "sanitizer runtime packaged into the FMU:\n${entries}")
endif()
message(STATUS "sanitized.fmu: no sanitizer runtime inside; packaging warned")
