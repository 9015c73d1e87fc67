# Geometrically nonlinear CalculiX references of issue 13 (ccx_reference.py: deck generator, runner,
# .dat parser): the mesh and step convergence study of each committed CSV in tests/data/calculix.
# Opt-in (tens of minutes of CalculiX on two cores):
#   cmake --build build --target calculix_references
# or configure with -DFLEXFLIGHT_CALCULIX_TESTS=ON and run `ctest -L calculix`.
option(FLEXFLIGHT_CALCULIX_TESTS "Register the CalculiX reference studies as ctest calculix.* (label calculix)" OFF)
find_program(FLEXFLIGHT_CCX ccx)
set(calculix_cases pendulum spinup)
set(calculix_commands "")
foreach(case ${calculix_cases})
  set(cmd_${case} ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/ccx_reference.py ${case}
      --work ${CMAKE_BINARY_DIR}/calculix --ccx ${FLEXFLIGHT_CCX}
      --check ${PROJECT_SOURCE_DIR}/tests/data/calculix/${case}_tip.csv)
  list(APPEND calculix_commands COMMAND ${cmd_${case}})
endforeach()
if(FLEXFLIGHT_CCX)
  add_custom_target(calculix_references ${calculix_commands} USES_TERMINAL
    COMMENT "CalculiX reference studies (runs in ${CMAKE_BINARY_DIR}/calculix)")
  if(FLEXFLIGHT_CALCULIX_TESTS)
    foreach(case ${calculix_cases})
      add_test(NAME calculix.${case} COMMAND ${cmd_${case}})
      set_tests_properties(calculix.${case} PROPERTIES LABELS calculix TIMEOUT 14400)
    endforeach()
  endif()
elseif(FLEXFLIGHT_CALCULIX_TESTS)
  message(FATAL_ERROR "FLEXFLIGHT_CALCULIX_TESTS=ON but no ccx (CalculiX) found")
endif()
