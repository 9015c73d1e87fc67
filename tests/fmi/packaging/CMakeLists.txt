# Every packaged FMU is a well-formed, self-contained archive (checked after unpacking, with ldd).
get_property(fmus GLOBAL PROPERTY FLEXFLIGHT_FMUS)
set(files "")
foreach(f ${fmus})
  get_target_property(dir ${f}_fmu LIBRARY_OUTPUT_DIRECTORY)  # <out>/<name>/binaries/linux64
  get_filename_component(dir ${dir}/../../.. ABSOLUTE)
  list(APPEND files ${dir}/${f}.fmu)
endforeach()
# A sanitized build's FMUs need the host's sanitizer runtimes by design (cmake/PackageFMU.cmake
# does not copy them): there the check would only report that.
if(CMAKE_CXX_FLAGS MATCHES "-fsanitize")
  message(STATUS "fmu_archives_self_contained: not registered in a sanitized build (its FMUs load only in a sanitized host)")
else()
  add_test(NAME fmu_archives_self_contained
           COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/check_fmu_archive.py ${files})
endif()
add_test(NAME fmu_archive_checker_catches_leaks
         COMMAND ${CMAKE_COMMAND} -E env
                 sh -c "${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/make_leaky_fmu.py leaky.fmu && ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_fmu_archive.py --expect-failure leaky.fmu"
         WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})

# Every packaged FMU passes the bundled compliance check (schema, prose rules, load, step, state).
if(TARGET flexflight)
  foreach(f ${fmus})
    get_target_property(dir ${f}_fmu LIBRARY_OUTPUT_DIRECTORY)
    get_filename_component(dir ${dir}/../../.. ABSOLUTE)
    add_test(NAME fmu_check_${f} COMMAND flexflight check ${dir}/${f}.fmu)
  endforeach()
endif()

# The committed modelDescriptions are what their authoring scripts write (the XML is the source
# of truth the build reads; the scripts, sharing fmi2/tools/model_description.py, must not drift).
foreach(f aero flight)
  add_test(NAME model_description_authored_${f}
           COMMAND sh -c "${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/fmu_${f}/tools/write_${f}_xml.py ${f}.xml && ${CMAKE_COMMAND} -E compare_files ${f}.xml ${PROJECT_SOURCE_DIR}/modelDescriptions/${f}.xml"
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
endforeach()
