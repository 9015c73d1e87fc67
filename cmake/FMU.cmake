# flexflight_add_fmu(NAME <name> XML <modelDescription.xml> SOURCES <src...>
#                    [LIBRARIES <libs...>] [RESOURCES <files...>] [DOCUMENTATION <index.html>]
#                    [OUTPUT_DIR <dir>])
#
# Generates the value-reference table from the XML (the single source of truth) and creates
#   <name>_model  static library: model glue + generated table + fmi2 framework. White-box tests
#                 link it and call the fmi2 functions directly (one FMU per test executable).
#   <name>_fmu    the FMU's shared object, exporting only the fmi2* symbols.
#   <name>.fmu    packaged in OUTPUT_DIR (default build/fmus), built by `all`.
# The shared object carries DT_RPATH=$ORIGIN (not RUNPATH, so it also covers the dependencies of
# the libraries copied beside it); every shared library it needs beyond the platform's C/C++
# runtime is copied into binaries/linux64 at packaging time.
set(FLEXFLIGHT_FMU_CMAKE_DIR ${CMAKE_CURRENT_LIST_DIR})
# Sets RUNPATH $ORIGIN on copied libraries that have none (cmake/PackageFMU.cmake).
find_program(PATCHELF_EXECUTABLE patchelf REQUIRED)

function(flexflight_add_fmu)
  cmake_parse_arguments(F "" "NAME;XML;DOCUMENTATION;OUTPUT_DIR" "SOURCES;LIBRARIES;RESOURCES" ${ARGN})
  if(NOT F_OUTPUT_DIR)
    set(F_OUTPUT_DIR ${CMAKE_BINARY_DIR}/fmus)
  endif()
  get_filename_component(xml ${F_XML} ABSOLUTE)
  set(gen_dir ${CMAKE_CURRENT_BINARY_DIR}/generated/${F_NAME})
  set(gen_base ${gen_dir}/${F_NAME}_variables)
  add_custom_command(
    OUTPUT ${gen_base}.hpp ${gen_base}.cpp
    COMMAND ${CMAKE_COMMAND} -E make_directory ${gen_dir}
    COMMAND Python3::Interpreter ${PROJECT_SOURCE_DIR}/fmi2/tools/generate_variables.py
            ${xml} ${gen_base} flexflight::fmu::${F_NAME}::vr
    DEPENDS ${xml} ${PROJECT_SOURCE_DIR}/fmi2/tools/generate_variables.py
    COMMENT "Generating value references of ${F_NAME} from ${F_XML}")

  add_library(${F_NAME}_model STATIC ${F_SOURCES} $<TARGET_OBJECTS:flexflight_fmi2_objects> ${gen_base}.cpp
              ${gen_base}.hpp)
  target_include_directories(${F_NAME}_model PUBLIC ${gen_dir})
  target_link_libraries(${F_NAME}_model PUBLIC flexflight_fmi2 ${F_LIBRARIES})
  set_target_properties(${F_NAME}_model PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)

  file(READ ${xml} xml_text)
  string(REGEX MATCH "modelIdentifier=\"([A-Za-z0-9_]+)\"" _ "${xml_text}")
  set(model_id ${CMAKE_MATCH_1})
  if(NOT model_id)
    message(FATAL_ERROR "${F_XML}: no CoSimulation modelIdentifier found")
  endif()

  set(stage ${F_OUTPUT_DIR}/${F_NAME})
  add_library(${F_NAME}_fmu MODULE ${FLEXFLIGHT_FMU_CMAKE_DIR}/fmu_entry.cpp)
  target_link_libraries(${F_NAME}_fmu PRIVATE "$<LINK_LIBRARY:WHOLE_ARCHIVE,${F_NAME}_model>")
  target_link_options(${F_NAME}_fmu PRIVATE
    -Wl,--version-script=${FLEXFLIGHT_FMU_CMAKE_DIR}/fmi2_exports.map
    -Wl,--disable-new-dtags -Wl,--no-undefined -static-libgcc)
  set_target_properties(${F_NAME}_fmu PROPERTIES
    PREFIX "" OUTPUT_NAME ${model_id}
    LIBRARY_OUTPUT_DIRECTORY ${stage}/binaries/linux64
    BUILD_RPATH "$ORIGIN" INSTALL_RPATH "$ORIGIN" BUILD_WITH_INSTALL_RPATH ON
    CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON
    LINK_DEPENDS ${FLEXFLIGHT_FMU_CMAKE_DIR}/fmi2_exports.map)

  set(resources "")
  foreach(r ${F_RESOURCES})
    get_filename_component(ra ${r} ABSOLUTE)
    list(APPEND resources ${ra})
  endforeach()
  set(doc "")
  if(F_DOCUMENTATION)
    get_filename_component(doc ${F_DOCUMENTATION} ABSOLUTE)
  endif()
  set(fmu_file ${F_OUTPUT_DIR}/${F_NAME}.fmu)
  add_custom_command(
    OUTPUT ${fmu_file}
    COMMAND ${CMAKE_COMMAND} -DSTAGE=${stage} -DXML=${xml} -DSO=$<TARGET_FILE:${F_NAME}_fmu>
            "-DRESOURCES=${resources}" -DDOC=${doc} -DFMU=${fmu_file} -DNAME=${F_NAME} -DPATCHELF=${PATCHELF_EXECUTABLE}
            -P ${FLEXFLIGHT_FMU_CMAKE_DIR}/PackageFMU.cmake
    DEPENDS ${F_NAME}_fmu ${xml} ${resources} ${doc} ${FLEXFLIGHT_FMU_CMAKE_DIR}/PackageFMU.cmake
    COMMENT "Packaging ${fmu_file}"
    VERBATIM)  # keeps a list of several RESOURCES one argument (no ';' reaching the shell)
  add_custom_target(${F_NAME}_package ALL DEPENDS ${fmu_file})
  set_property(GLOBAL APPEND PROPERTY FLEXFLIGHT_FMUS ${F_NAME})
endfunction()
