# Unit and verification tests of the aero core. Meshes are generated from the .geo scripts in
# geo/ with the gmsh CLI at build time (ASCII and binary MSH 4.1).
# A missing mesher is a configure error, never a silent skip of the aero tests.
find_program(GMSH_EXECUTABLE gmsh)
if(NOT GMSH_EXECUTABLE)
  message(FATAL_ERROR "gmsh not found: the aero tests generate their meshes with it. Install it "
                      "(scripts/install-deps.sh installs the Debian package gmsh) or pass "
                      "-DGMSH_EXECUTABLE=/path/to/gmsh.")
endif()
set(AERO_MESH_DIR ${CMAKE_CURRENT_BINARY_DIR}/meshes)
set(AERO_GEO_DIR ${CMAKE_CURRENT_SOURCE_DIR}/geo)
file(MAKE_DIRECTORY ${AERO_MESH_DIR})
set(aero_meshes "")
# aero_mesh(<output name> <geo (in geo/ or an absolute path)> [BINARY] [setnumber args...])
function(aero_mesh name geo)
  set(extra ${ARGN})
  set(fmt -format msh41)
  list(FIND extra BINARY has_bin)
  if(NOT has_bin EQUAL -1)
    list(REMOVE_ITEM extra BINARY)
    list(APPEND fmt -bin)
  endif()
  set(out ${AERO_MESH_DIR}/${name}.msh)
  if(NOT IS_ABSOLUTE ${geo})
    set(geo ${AERO_GEO_DIR}/${geo})
  endif()
  add_custom_command(OUTPUT ${out}
    COMMAND ${GMSH_EXECUTABLE} -3 ${geo} ${fmt} ${extra} -o ${out} > ${AERO_MESH_DIR}/${name}.log
    DEPENDS ${geo} VERBATIM)
  set(aero_meshes ${aero_meshes} ${out} PARENT_SCOPE)
endfunction()

aero_mesh(box box.geo)
aero_mesh(box_bin box.geo BINARY)
aero_mesh(box_fine box.geo -setnumber h 0.125)
aero_mesh(stretched stretched.geo)
aero_mesh(hybrid hybrid.geo)
aero_mesh(hybrid_bin hybrid.geo BINARY)
aero_mesh(wedge wedge.geo)
aero_mesh(wedge_coarse wedge.geo -setnumber h 0.05)
aero_mesh(airfoil airfoil.geo -setnumber ha 0.02 -setnumber hf 0.08)
aero_mesh(airfoil_thin airfoil.geo -setnumber ha 0.02 -setnumber hf 0.08 -setnumber tau 0.0075)
aero_mesh(airfoil_h01 airfoil.geo -setnumber ha 0.01 -setnumber hf 0.08)
option(FLEXFLIGHT_AERO_PITCHING_FINE "opt-in pitching sections on refined grids and the 3 % one on the coarse grid (minutes)" OFF)
if(FLEXFLIGHT_AERO_PITCHING_FINE)
  aero_mesh(airfoil_thin_fine airfoil.geo -setnumber ha 0.01 -setnumber hf 0.04 -setnumber tau 0.0075)
  aero_mesh(airfoil_fine airfoil.geo -setnumber ha 0.01 -setnumber hf 0.04)
endif()
aero_mesh(bump_1 bump.geo -setnumber h 0.1)
aero_mesh(bump_2 bump.geo -setnumber h 0.0707)
aero_mesh(bump_3 bump.geo -setnumber h 0.05)
aero_mesh(tube_50 tube.geo -setnumber N 50)
aero_mesh(tube_100 tube.geo -setnumber N 100)
aero_mesh(tube_200 tube.geo -setnumber N 200)
aero_mesh(plate plate.geo)
aero_mesh(plate_coarse plate.geo -setnumber h 0.1)
aero_mesh(blayer blayer.geo)
# AGARD 445.6 wing (block-implicit solver, test_implicit.cpp): coarse for CI.
aero_mesh(agard445 agard445.geo -setnumber hb 0.02 -setnumber hf 0.4 BINARY)
# The 2D section of the M 2 diamond wing benchmark (bench/aero/diamond_slab.geo, one copy of the
# geometry for the benchmark and the test), uniform and refined at the sharp edges.
set(slab_geo ${PROJECT_SOURCE_DIR}/bench/aero/diamond_slab.geo)
aero_mesh(diamond_slab ${slab_geo} -setnumber hb 0.025 -setnumber hf 0.1 BINARY)
aero_mesh(diamond_slab_edges ${slab_geo} -setnumber hb 0.025 -setnumber hf 0.1 -setnumber edges 1 BINARY)
# The drag study's uniform sequence (bench/aero/run_drag_study.sh sizes 12k 25k [50k above] 100k
# 200k, 998 to 8,285 nodes) and the 50k one with the far field twice as far.
aero_mesh(diamond_slab_6k ${slab_geo} -setnumber hb 0.05 -setnumber hf 0.2 BINARY)
aero_mesh(diamond_slab_12k ${slab_geo} -setnumber hb 0.0397 -setnumber hf 0.159 BINARY)
aero_mesh(diamond_slab_25k ${slab_geo} -setnumber hb 0.0315 -setnumber hf 0.126 BINARY)
aero_mesh(diamond_slab_100k ${slab_geo} -setnumber hb 0.0198 -setnumber hf 0.079 BINARY)
aero_mesh(diamond_slab_200k ${slab_geo} -setnumber hb 0.015 -setnumber hf 0.065 BINARY)
aero_mesh(diamond_slab_ybox1 ${slab_geo} -setnumber hb 0.025 -setnumber hf 0.1 -setnumber ybox 1 BINARY)
# The same airfoil in one layer of prisms (test_sharp_edges.cpp: split nodes on prisms and quads).
aero_mesh(diamond_prisms diamond_prisms.geo)
# Manufactured-solution grid sequences (test_mms.cpp): unit cube, tetrahedra and mixed cells.
foreach(N 8 16 32)
  aero_mesh(mms_tet_${N} cube.geo -setnumber N ${N} -setnumber cells 0 BINARY)
  aero_mesh(mms_prism_${N} cube.geo -setnumber N ${N} -setnumber cells 1 BINARY)
  aero_mesh(mms_hex_${N} cube.geo -setnumber N ${N} -setnumber cells 2 BINARY)
endforeach()
aero_mesh(mms_tet_1 box.geo -setnumber h 0.125)
aero_mesh(mms_tet_2 box.geo -setnumber h 0.1)
aero_mesh(mms_tet_3 box.geo -setnumber h 0.0833333333)
aero_mesh(mms_tet_4 box.geo -setnumber h 0.0625)
aero_mesh(mms_mixed_1 mixed.geo -setnumber h 0.125)
aero_mesh(mms_mixed_2 mixed.geo -setnumber h 0.1)
aero_mesh(mms_mixed_3 mixed.geo -setnumber h 0.0833333333)
aero_mesh(mms_mixed_4 mixed.geo -setnumber h 0.0625)
option(FLEXFLIGHT_AERO_IMPLICIT_LONG "opt-in: the AGARD wing converged by LU-SGS too (minutes)" OFF)
option(FLEXFLIGHT_AERO_MMS_FINE "opt-in finer manufactured-solution sequences (minutes)" OFF)
if(FLEXFLIGHT_AERO_MMS_FINE)
  aero_mesh(mms_tet_5 box.geo -setnumber h 0.045 BINARY)
  aero_mesh(mms_tet_6 box.geo -setnumber h 0.03125 BINARY)
  aero_mesh(mms_mixed_5 mixed.geo -setnumber h 0.05 BINARY)
  aero_mesh(mms_mixed_6 mixed.geo -setnumber h 0.0357142857 BINARY)
endif()
add_custom_command(OUTPUT ${AERO_MESH_DIR}/pyramids_bin.msh
  COMMAND ${GMSH_EXECUTABLE} ${AERO_GEO_DIR}/pyramids.msh -save -bin -format msh41
          -o ${AERO_MESH_DIR}/pyramids_bin.msh > ${AERO_MESH_DIR}/pyramids_bin.log
  DEPENDS ${AERO_GEO_DIR}/pyramids.msh VERBATIM)
list(APPEND aero_meshes ${AERO_MESH_DIR}/pyramids_bin.msh)
add_custom_target(aero_test_meshes DEPENDS ${aero_meshes})

add_executable(aero_unit_tests
  test_mesh.cpp
  test_dual.cpp
  test_sharp_edges.cpp
  test_flux.cpp
  test_block_solver.cpp)
add_executable(aero_flow_tests
  test_wedge.cpp
  test_unsteady.cpp
  test_conservation.cpp
  test_rest.cpp
  test_mms.cpp
  test_diamond_slab.cpp)
add_executable(aero_ale_tests
  test_ale.cpp
  test_partition.cpp
  test_tet_metrics.cpp)
# The block-implicit solver on flows (issue 11).
add_executable(aero_implicit_tests
  test_implicit.cpp)
# Mesh deformation, control surfaces, mesh quality, spline transfer (issue 9).
add_executable(aero_motion_tests
  test_deformation.cpp
  test_spline_transfer.cpp)
# Pitching airfoil against linear theory (the slowest aero tests, each about a minute of one
# core or less); label validation (ctest -L validation).
add_executable(aero_pitching_tests
  test_pitching.cpp)
foreach(t aero_unit_tests aero_flow_tests aero_ale_tests aero_implicit_tests aero_motion_tests aero_pitching_tests)
  add_dependencies(${t} aero_test_meshes)
  target_link_libraries(${t} PRIVATE flexflight_aero_core GTest::gtest_main)
  target_compile_definitions(${t} PRIVATE AERO_MESH_DIR="${AERO_MESH_DIR}" AERO_GEO_DIR="${AERO_GEO_DIR}"
                             $<$<BOOL:${FLEXFLIGHT_AERO_MMS_FINE}>:AERO_MMS_FINE>
                             $<$<BOOL:${FLEXFLIGHT_AERO_PITCHING_FINE}>:AERO_PITCHING_FINE>
                             $<$<BOOL:${FLEXFLIGHT_AERO_IMPLICIT_LONG}>:AERO_IMPLICIT_LONG>)
  if(t STREQUAL aero_pitching_tests)
    gtest_discover_tests(${t} TEST_PREFIX "aero." DISCOVERY_TIMEOUT 60 PROPERTIES LABELS validation) # one value: a list would pass only its first
  else()
    gtest_discover_tests(${t} TEST_PREFIX "aero." DISCOVERY_TIMEOUT 60)
  endif()
endforeach()
