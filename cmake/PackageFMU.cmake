# Assembles an FMU directory and zips it (run at build time by flexflight_add_fmu).
# Inputs: STAGE XML SO RESOURCES DOC FMU NAME PATCHELF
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

# Libraries copied by an earlier packaging would be found again through their RUNPATH $ORIGIN
# and conflict with the system's: start from the FMU's own .so alone.
file(GLOB stale ${STAGE}/binaries/linux64/*.so*)
get_filename_component(so_real ${SO} REALPATH)
foreach(f ${stale})
  get_filename_component(f_real ${f} REALPATH)
  if(NOT f_real STREQUAL so_real)
    file(REMOVE ${f})
  endif()
endforeach()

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
# A sanitized build (-fsanitize=...) links its runtimes (libasan, libubsan, 5-22 MB each); they
# work only when the host process loads them first, so they are never copied into an FMU: such
# an FMU runs in a sanitized master (the sanitizer tests) and is no product.
set(sanitizer_runtimes "")
foreach(d ${deps})
  get_filename_component(base ${d} NAME)
  if(base MATCHES "^lib(asan|ubsan|tsan|lsan|hwasan)\\.so|^libclang_rt\\.")
    list(APPEND sanitizer_runtimes ${base})
    list(REMOVE_ITEM deps ${d})
  endif()
endforeach()
if(sanitizer_runtimes)
  message(WARNING "${NAME}.fmu: built with sanitizers (${sanitizer_runtimes} not copied into the FMU); "
                  "it loads only in a sanitized host process. Package FMUs from a build without -fsanitize.")
endif()
# A copied library that has no RPATH/RUNPATH of its own (Debian's LAPACK, BLAS, gfortran...) gets
# RUNPATH $ORIGIN, so that its own dependencies resolve beside it too, however it is loaded.
foreach(d ${deps})
  get_filename_component(real ${d} REALPATH)
  get_filename_component(base ${d} NAME)
  set(copy ${STAGE}/binaries/linux64/${base})
  configure_file(${real} ${copy} COPYONLY)
  execute_process(COMMAND ${PATCHELF} --print-rpath ${copy} OUTPUT_VARIABLE rp OUTPUT_STRIP_TRAILING_WHITESPACE RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${NAME}.fmu: patchelf cannot read ${copy}")
  endif()
  if(rp STREQUAL "")
    execute_process(COMMAND ${PATCHELF} --set-rpath "$ORIGIN" ${copy} RESULT_VARIABLE rc)
    if(NOT rc EQUAL 0)
      message(FATAL_ERROR "${NAME}.fmu: patchelf --set-rpath failed on ${copy}")
    endif()
  endif()
endforeach()

file(REMOVE ${FMU})
file(GLOB entries RELATIVE ${STAGE} ${STAGE}/*)
execute_process(COMMAND ${CMAKE_COMMAND} -E tar cf ${FMU} --format=zip ${entries}
                WORKING_DIRECTORY ${STAGE} RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "${NAME}.fmu: zip failed (${rc})")
endif()
