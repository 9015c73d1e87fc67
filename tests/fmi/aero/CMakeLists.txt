# The aero FMU through the FMI API (white box: links aero_model). The packaged wing resources
# are build products of the aero FMU; the millimetre copy of its mesh is made here.
find_program(GMSH_EXECUTABLE gmsh REQUIRED)
set(mm_mesh ${CMAKE_CURRENT_BINARY_DIR}/plate_wing_mm.msh)
add_custom_command(OUTPUT ${mm_mesh}
  COMMAND ${GMSH_EXECUTABLE} -3 ${PROJECT_SOURCE_DIR}/examples/plate_wing/plate_wing.geo -format msh41
          -setnumber Mesh.ScalingFactor 1000 -o ${mm_mesh} > ${CMAKE_CURRENT_BINARY_DIR}/plate_wing_mm.log
  DEPENDS ${PROJECT_SOURCE_DIR}/examples/plate_wing/plate_wing.geo VERBATIM)
# The same wing with its rear half as the control-surface marker "flap".
set(flap_mesh ${CMAKE_CURRENT_BINARY_DIR}/plate_wing_flap.msh)
add_custom_command(OUTPUT ${flap_mesh}
  COMMAND ${GMSH_EXECUTABLE} -3 ${PROJECT_SOURCE_DIR}/examples/plate_wing/plate_wing.geo -format msh41
          -setnumber flap 1 -o ${flap_mesh} > ${CMAKE_CURRENT_BINARY_DIR}/plate_wing_flap.log
  DEPENDS ${PROJECT_SOURCE_DIR}/examples/plate_wing/plate_wing.geo VERBATIM)
# The M 2 diamond slab of tests/unit/aero (bench/aero/diamond_slab.geo, its 998-node mesh).
set(slab_mesh ${CMAKE_CURRENT_BINARY_DIR}/diamond_slab_12k.msh)
add_custom_command(OUTPUT ${slab_mesh}
  COMMAND ${GMSH_EXECUTABLE} -3 ${PROJECT_SOURCE_DIR}/bench/aero/diamond_slab.geo -format msh41 -bin
          -setnumber hb 0.0397 -setnumber hf 0.159 -o ${slab_mesh} > ${CMAKE_CURRENT_BINARY_DIR}/diamond_slab_12k.log
  DEPENDS ${PROJECT_SOURCE_DIR}/bench/aero/diamond_slab.geo VERBATIM)
add_custom_target(aero_fmu_test_meshes DEPENDS ${mm_mesh} ${flap_mesh} ${slab_mesh})
add_executable(aero_fmu_tests aero_fmu_tests.cpp aero_fmu_euler_tests.cpp aero_fmu_sharp_edge_tests.cpp)
target_link_libraries(aero_fmu_tests PRIVATE aero_model flexflight_aero_models flexflight_modal GTest::gtest_main)
target_include_directories(aero_fmu_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/.. ${PROJECT_SOURCE_DIR}/tests/unit)  # plate.hpp: rigid modes
target_compile_definitions(aero_fmu_tests PRIVATE
  FLEXFLIGHT_AERO_RESOURCES="${CMAKE_BINARY_DIR}/fmu_aero/fmu"
  FLEXFLIGHT_AERO_MM_MESH="${mm_mesh}"
  FLEXFLIGHT_AERO_FLAP_MESH="${flap_mesh}"
  FLEXFLIGHT_AERO_SLAB_MESH="${slab_mesh}")
add_dependencies(aero_fmu_tests aero_package aero_fmu_test_meshes)
gtest_discover_tests(aero_fmu_tests DISCOVERY_TIMEOUT 60)
