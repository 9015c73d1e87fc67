# Optional checks of the packaged FMUs (build/fmus/*.fmu) with external validators:
#   FMPy (validate + 1 s co-simulation + state round trip, test_fmpy.py) and the
#   FMU Compliance Checker (fmuCheck). Neither is a Debian package; see docs for how to get them.
#   -DFLEXFLIGHT_FMPY_PATH=<FMPy>/src      (empty: `import fmpy` from the normal python path)
#   -DFLEXFLIGHT_FMPY_PYTHON=<python3>     (empty: the project's Python3, then /usr/bin/python3)
#   -DFLEXFLIGHT_FMUCHECK=<fmuCheck.linux64>
#   -DFLEXFLIGHT_OMSIMULATOR=<OMSimulator>  (each FMU alone, and the pendulum exported as .ssp:
#                                            OMSimulator's master against flexflight's Jacobi)
# Tests that cannot run are not added; configure prints why.
set(FLEXFLIGHT_FMPY_PATH "" CACHE PATH "FMPy source directory (the one holding fmpy/); empty: normal python path")
set(FLEXFLIGHT_FMPY_PYTHON "" CACHE FILEPATH "Python interpreter for the FMPy tests; empty: auto")
set(FLEXFLIGHT_FMUCHECK "" CACHE FILEPATH "FMU Compliance Checker executable (fmuCheck.linux64); empty: no fmuCheck tests")
set(FLEXFLIGHT_OMSIMULATOR "" CACHE FILEPATH "OMSimulator executable; empty: no OMSimulator tests")
option(FLEXFLIGHT_FMUCHECK_WARNINGS_FAIL "fmuCheck warnings fail the test (errors always do)" ON)

if(NOT TARGET flight_package)
  message(STATUS "External FMU validators: no flight_package target, tests skipped")
  return()
endif()

# Packaged product FMUs: those flexflight_add_fmu put in FLEXFLIGHT_FMU_DIR (build/fmus).
# The stage dir of <name>_fmu is <output dir>/<name>/binaries/linux64 (cmake/FMU.cmake).
get_property(fmu_names GLOBAL PROPERTY FLEXFLIGHT_FMUS)
set(fmu_dir ${CMAKE_BINARY_DIR}/fmus)
if(FLEXFLIGHT_FMU_DIR)
  set(fmu_dir ${FLEXFLIGHT_FMU_DIR})
endif()
set(packaged "")
foreach(n IN LISTS fmu_names)
  if(TARGET ${n}_package AND TARGET ${n}_fmu)
    get_target_property(so_dir ${n}_fmu LIBRARY_OUTPUT_DIRECTORY)
    get_filename_component(out_dir ${so_dir}/../../.. ABSOLUTE)
    if(out_dir STREQUAL fmu_dir)
      list(APPEND packaged ${n})
    endif()
  endif()
endforeach()

# --- FMPy -----------------------------------------------------------------------------------
set(fmpy_env "")
if(FLEXFLIGHT_FMPY_PATH)
  set(fmpy_env "PYTHONPATH=${FLEXFLIGHT_FMPY_PATH}")
endif()
if(FLEXFLIGHT_FMPY_PYTHON)
  set(candidates ${FLEXFLIGHT_FMPY_PYTHON})
else()
  # The project's interpreter may lack numpy/lxml (e.g. a pyenv one first on PATH).
  set(candidates ${Python3_EXECUTABLE} /usr/bin/python3)
  list(REMOVE_DUPLICATES candidates)
endif()
set(fmpy_python "")
foreach(py IN LISTS candidates)
  if(NOT EXISTS ${py})
    continue()
  endif()
  execute_process(
    COMMAND ${CMAKE_COMMAND} -E env ${fmpy_env}
            ${py} -c "import fmpy, fmpy.validation, numpy; print(fmpy.__version__)"
    RESULT_VARIABLE rc OUTPUT_VARIABLE fmpy_version ERROR_VARIABLE fmpy_err
    OUTPUT_STRIP_TRAILING_WHITESPACE)
  if(rc EQUAL 0)
    set(fmpy_python ${py})
    break()
  endif()
  string(REGEX MATCH "[A-Za-z]*Error: [^\n]*" why "${fmpy_err}")
  message(STATUS "External FMU validators: ${py} cannot import fmpy (${why})")
endforeach()

if(fmpy_python)
  message(STATUS "External FMU validators: FMPy ${fmpy_version} with ${fmpy_python}; tests for: ${packaged}")
  foreach(n IN LISTS packaged)
    set(fmu ${fmu_dir}/${n}.fmu)
    add_test(NAME external_fmpy_validate_${n}
             COMMAND ${fmpy_python} ${CMAKE_CURRENT_SOURCE_DIR}/test_fmpy.py --validate-only ${fmu})
    add_test(NAME external_fmpy_cosim_${n}
             COMMAND ${fmpy_python} ${CMAKE_CURRENT_SOURCE_DIR}/test_fmpy.py --stop-time 1 --step-size 0.01 ${fmu})
    set_tests_properties(external_fmpy_validate_${n} external_fmpy_cosim_${n} PROPERTIES
      ENVIRONMENT "${fmpy_env}" REQUIRED_FILES ${fmu} LABELS "external;fmi" TIMEOUT 300)
  endforeach()
else()
  message(STATUS "External FMU validators: FMPy not importable (FLEXFLIGHT_FMPY_PATH='${FLEXFLIGHT_FMPY_PATH}'), FMPy tests skipped")
endif()

# --- FMU Compliance Checker -----------------------------------------------------------------
if(FLEXFLIGHT_FMUCHECK)
  if(NOT EXISTS ${FLEXFLIGHT_FMUCHECK})
    message(FATAL_ERROR "FLEXFLIGHT_FMUCHECK=${FLEXFLIGHT_FMUCHECK} does not exist; "
                        "give the path to fmuCheck.linux64 or set it empty")
  endif()
  message(STATUS "External FMU validators: fmuCheck ${FLEXFLIGHT_FMUCHECK}; tests for: ${packaged}")
  # fmuCheck exits 0 after non-fatal errors, so the verdict comes from its summary:
  # it must be printed (the run completed) and report zero problems.
  set(fail_regex "[1-9][0-9]* Error\\(s\\)" "Fatal error\\(s\\)" "[1-9][0-9]* warning\\(s\\) and error\\(s\\)")
  if(FLEXFLIGHT_FMUCHECK_WARNINGS_FAIL)
    list(APPEND fail_regex "[1-9][0-9]* Warning\\(s\\)")
  endif()
  foreach(n IN LISTS packaged)
    set(fmu ${fmu_dir}/${n}.fmu)
    # -k cs: XML + co-simulation (the FMUs have no ME); -l 3: print warnings and errors.
    add_test(NAME external_fmucheck_${n}
             COMMAND ${FLEXFLIGHT_FMUCHECK} -k cs -l 3 -s 1 -h 0.01
                     -o ${CMAKE_CURRENT_BINARY_DIR}/fmucheck_${n}.csv -t ${CMAKE_CURRENT_BINARY_DIR} ${fmu}
             WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
    set_tests_properties(external_fmucheck_${n} PROPERTIES
      PASS_REGULAR_EXPRESSION "Checker reported:"
      FAIL_REGULAR_EXPRESSION "${fail_regex}"
      REQUIRED_FILES ${fmu} LABELS "external;fmi" TIMEOUT 300)
  endforeach()
else()
  message(STATUS "External FMU validators: FLEXFLIGHT_FMUCHECK not set, fmuCheck tests skipped")
endif()

# --- OMSimulator ----------------------------------------------------------------------------
if(FLEXFLIGHT_OMSIMULATOR)
  if(NOT EXISTS ${FLEXFLIGHT_OMSIMULATOR})
    message(FATAL_ERROR "FLEXFLIGHT_OMSIMULATOR=${FLEXFLIGHT_OMSIMULATOR} does not exist; "
                        "give the path to the OMSimulator executable or set it empty")
  endif()
  message(STATUS "External FMU validators: OMSimulator ${FLEXFLIGHT_OMSIMULATOR}; tests for: ${packaged}, pendulum")
  set(oms_script ${CMAKE_CURRENT_SOURCE_DIR}/test_omsimulator.py)
  foreach(n IN LISTS packaged)
    add_test(NAME external_omsimulator_${n}
             COMMAND ${Python3_EXECUTABLE} ${oms_script} --omsimulator ${FLEXFLIGHT_OMSIMULATOR}
                     --work ${CMAKE_CURRENT_BINARY_DIR} --stop-time 0.1 --step-size 0.001 fmu ${fmu_dir}/${n}.fmu
             WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
    set_tests_properties(external_omsimulator_${n} PROPERTIES
      REQUIRED_FILES ${fmu_dir}/${n}.fmu LABELS "external;fmi" TIMEOUT 300)
  endforeach()
  # The flexible pendulum (structure + flight; no String parameters, which OMSimulator does not
  # set from an SSP: OMSimulator issue #1518) as an archive of `flexflight export`.
  if(TARGET flexflight AND "structure" IN_LIST packaged AND "flight" IN_LIST packaged)
    add_test(NAME external_omsimulator_pendulum_ssp
             COMMAND ${Python3_EXECUTABLE} ${oms_script} --omsimulator ${FLEXFLIGHT_OMSIMULATOR}
                     --flexflight $<TARGET_FILE:flexflight> --fmu-dir ${fmu_dir}
                     --work ${CMAKE_CURRENT_BINARY_DIR}/oms_pendulum --stop-time 1.5 --tolerance 5e-8
                     scenario ${PROJECT_SOURCE_DIR}/examples/pendulum/pendulum.ssd)
    set_tests_properties(external_omsimulator_pendulum_ssp PROPERTIES LABELS "external;fmi" TIMEOUT 600)
  endif()
else()
  message(STATUS "External FMU validators: FLEXFLIGHT_OMSIMULATOR not set, OMSimulator tests skipped")
endif()
