# Mutation check of the rigid-flexible coupling terms (issue 12; table in docs/validation.md): removes
# or flips each term in a scratch copy of the source, rebuilds structure_unit_tests there and shows
# the dynamics tests fail for every one. Opt-in (about 15 minutes on two cores):
#   cmake --build build --target mutation_check
# or configure with -DFLEXFLIGHT_MUTATION_TESTS=ON and run `ctest -L mutation`.
option(FLEXFLIGHT_MUTATION_TESTS "Register the coupling-term mutation check as ctest coupling_mutations (label mutation)" OFF)
set(mutation_cmd ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/run_coupling_mutations.py --source ${PROJECT_SOURCE_DIR}
    --work ${CMAKE_BINARY_DIR}/mutation --shared-data ${FLEXFLIGHT_SHARED_DATA})
add_custom_target(mutation_check COMMAND ${mutation_cmd} USES_TERMINAL
  COMMENT "Mutation check of the coupling terms (scratch copy in ${CMAKE_BINARY_DIR}/mutation)")
if(FLEXFLIGHT_MUTATION_TESTS)
  add_test(NAME coupling_mutations COMMAND ${mutation_cmd})
  set_tests_properties(coupling_mutations PROPERTIES LABELS mutation TIMEOUT 3600)
endif()
