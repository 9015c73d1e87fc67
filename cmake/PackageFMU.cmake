# Assembles an FMU directory and zips it (run at build time by flexflight_add_fmu).
# Inputs: STAGE XML SO RESOURCES DOC FMU NAME
file(MAKE_DIRECTORY ${STAGE}/resources ${STAGE}/documentation ${STAGE}/binaries/linux64)
configure_file(${XML} ${STAGE}/modelDescription.xml COPYONLY)
foreach(r ${RESOURCES})
  file(COPY ${r} DESTINATION ${STAGE}/resources)
endforeach()
if(DOC)
  configure_file(${DOC} ${STAGE}/documentation/index.html COPYONLY)
else()
  file(WRITE ${STAGE}/documentation/index.html
       "<!DOCTYPE html><html><head><title>${NAME}</title></head><body><h1>${NAME}</h1>\n"
       "<p>FlexFlight FMU. See the project's docs/ for the model and its variables.</p></body></html>\n")
endif()

# Copy every shared library the FMU needs, except the platform runtime an FMU may assume
# (glibc, libstdc++, libgcc_s, libgomp and the loader), beside the .so.
file(GET_RUNTIME_DEPENDENCIES
  LIBRARIES ${SO}
  RESOLVED_DEPENDENCIES_VAR deps
  UNRESOLVED_DEPENDENCIES_VAR missing
  PRE_EXCLUDE_REGEXES "^ld-linux" "^libc\\.so" "^libm\\.so" "^libdl\\.so" "^libpthread\\.so"
                      "^librt\\.so" "^libstdc\\+\\+\\.so" "^libgcc_s\\.so" "^libgomp\\.so" "^linux-vdso"
  POST_EXCLUDE_FILES_STRICT ${SO})
if(missing)
  message(FATAL_ERROR "${NAME}.fmu: unresolved shared libraries: ${missing}")
endif()
foreach(d ${deps})
  get_filename_component(real ${d} REALPATH)
  get_filename_component(base ${d} NAME)
  configure_file(${real} ${STAGE}/binaries/linux64/${base} COPYONLY)
endforeach()

file(REMOVE ${FMU})
file(GLOB entries RELATIVE ${STAGE} ${STAGE}/*)
execute_process(COMMAND ${CMAKE_COMMAND} -E tar cf ${FMU} --format=zip ${entries}
                WORKING_DIRECTORY ${STAGE} RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "${NAME}.fmu: zip failed (${rc})")
endif()
