# Input readers that refuse bad files (issue 14): byte stream of FMU states and checkpoints, Gmsh
# header counts, fmi2Integer ranges, a file size limit while unpacking, drivers that report a
# rejected mesh. The fuzz corpora (tests/fuzz/corpus) hold the bad files.
add_executable(reader_tests byte_stream_test.cpp gmsh_counts_test.cpp integer_range_test.cpp structure_inputs_test.cpp)
target_link_libraries(reader_tests PRIVATE flexflight_common flexflight_aero_core flexflight_structure_core flexflight_scenario
                      flexflight_algorithms GTest::gtest_main)
# mock_slave.hpp (tests/master)
target_include_directories(reader_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../master)
target_compile_definitions(reader_tests PRIVATE FUZZ_CORPUS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../fuzz/corpus")
gtest_discover_tests(reader_tests TEST_PREFIX "readers.")

add_executable(reader_binary_tests file_size_limit_test.cpp)
target_link_libraries(reader_binary_tests PRIVATE GTest::gtest_main)
target_compile_definitions(reader_binary_tests PRIVATE
  FLEXFLIGHT_BINARY="$<TARGET_FILE:flexflight>"
  FLEXFLIGHT_TEST_FMU_DIR="${FLEXFLIGHT_TEST_FMU_DIR}"
  OSCILLATOR_SSD="${PROJECT_SOURCE_DIR}/tests/integration/master/oscillator.ssd")
add_dependencies(reader_binary_tests flexflight mass_package spring_package)
gtest_discover_tests(reader_binary_tests TEST_PREFIX "readers.")

# The aero drivers print a rejected mesh's MeshError and exit 1 (they aborted on it). bench/ is
# added after tests/: the targets exist at generation time.
foreach(driver aero_bench aero_diamond_wing)
  if(FLEXFLIGHT_BUILD_BENCH AND benchmark_FOUND AND EXISTS ${PROJECT_SOURCE_DIR}/bench/aero/CMakeLists.txt)
    add_test(NAME readers.${driver}_rejected_mesh
      COMMAND sh -c "out=$(\"$0\" \"$1\" 2>&1); rc=$?; echo \"$out\"; [ $rc -eq 1 ] && echo \"$out\" | grep -q 'nodes_doubled.msh (byte [0-9]*): the \\$Nodes header declares 18 nodes'"
              $<TARGET_FILE:${driver}> ${CMAKE_CURRENT_SOURCE_DIR}/../fuzz/corpus/gmsh/nodes_doubled.msh)
  endif()
endforeach()

# Packaging a sanitized build's shared object: the sanitizer runtimes stay out of the FMU.
add_library(sanitized_probe MODULE sanitized_probe.c)
target_compile_options(sanitized_probe PRIVATE -fsanitize=address,undefined)
target_link_options(sanitized_probe PRIVATE -fsanitize=address,undefined)
add_test(NAME readers.package_sanitized_fmu
  COMMAND ${CMAKE_COMMAND} -DSO=$<TARGET_FILE:sanitized_probe> -DXML=${PROJECT_SOURCE_DIR}/tests/fmus/mass.xml
          -DPACKAGE=${PROJECT_SOURCE_DIR}/cmake/PackageFMU.cmake -DWORK=${CMAKE_CURRENT_BINARY_DIR}/sanitized_fmu
          -P ${CMAKE_CURRENT_SOURCE_DIR}/package_sanitized.cmake)

# FMU state deserialization on the probe FMU (tests/fmi/framework).
add_executable(reader_fmu_state_tests fmu_state_test.cpp)
target_link_libraries(reader_fmu_state_tests PRIVATE probe_model GTest::gtest_main)
target_include_directories(reader_fmu_state_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../fmi)
target_compile_definitions(reader_fmu_state_tests PRIVATE FUZZ_CORPUS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../fuzz/corpus")
gtest_discover_tests(reader_fmu_state_tests TEST_PREFIX "readers.")
