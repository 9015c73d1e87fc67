# Small FMUs for the master's tests, built with the project's slave framework and packaged into
# build/test-fmus/<name>.fmu (not into build/fmus: they are not part of the product).
set(FLEXFLIGHT_TEST_FMU_DIR ${CMAKE_BINARY_DIR}/test-fmus CACHE INTERNAL "Packaged test FMUs")
foreach(name mass spring faulty rigid_a rigid_b picky crashy)
  flexflight_add_fmu(NAME ${name}
    XML ${CMAKE_CURRENT_SOURCE_DIR}/${name}.xml
    SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/${name}.cpp
    OUTPUT_DIR ${FLEXFLIGHT_TEST_FMU_DIR})
endforeach()
