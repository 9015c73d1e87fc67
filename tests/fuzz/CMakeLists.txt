# Fuzz targets of the input readers (one LLVMFuzzerTestOneInput per reader, fuzz_<name>.cpp) and
# their corpora (corpus/<name>/: seeds and every input that once found a defect).
#
# Two builds use this folder:
# - FLEXFLIGHT_FUZZ_TARGETS=ON (a build of only the readers, with sanitizers): defines the
#   targets. FLEXFLIGHT_FUZZ_ENGINE=libfuzzer links them with clang's libFuzzer
#   (scripts/fuzz.sh); else with replay_main.cpp, which feeds each corpus file once.
# - the test build with FLEXFLIGHT_SANITIZER_REPLAY=ON (scripts/run-tests.sh, CI): builds the
#   readers and replay drivers with GCC's ASan + UBSan in the sub-build build/fuzz-replay and replays
#   every corpus as a ctest test (fuzz.replay.<name>). A sanitized build of the whole suite
#   does not fit the CI budget; this one builds the readers only.
set(fuzz_targets gmsh fe_input modal_model model_description ssd ssv checkpoint fmu_state)

if(FLEXFLIGHT_FUZZ_TARGETS)
  set(FLEXFLIGHT_FUZZ_ENGINE "replay" CACHE STRING "libfuzzer (clang -fsanitize=fuzzer) or replay")
  if(NOT TARGET probe_model)
    # The slave framework's probe FMU (tests/fmi/framework), for FMU state deserialization.
    flexflight_add_fmu(NAME probe XML ${PROJECT_SOURCE_DIR}/tests/fmi/framework/probe.xml
                       SOURCES ${PROJECT_SOURCE_DIR}/tests/fmi/framework/probe_model.cpp
                       OUTPUT_DIR ${CMAKE_BINARY_DIR}/test-fmus)
  endif()
  set(libs_gmsh flexflight_aero_core)
  set(libs_fe_input flexflight_structure_core)
  set(libs_modal_model flexflight_modal)
  set(libs_model_description flexflight_importer)
  set(libs_ssd flexflight_scenario)
  set(libs_ssv flexflight_scenario)
  set(libs_checkpoint flexflight_algorithms)
  set(libs_fmu_state probe_model)
  add_custom_target(fuzz_targets)
  foreach(t ${fuzz_targets})
    if(FLEXFLIGHT_FUZZ_ENGINE STREQUAL "libfuzzer")
      add_executable(fuzz_${t} fuzz_${t}.cpp)
      target_link_options(fuzz_${t} PRIVATE -fsanitize=fuzzer)
    else()
      add_executable(fuzz_${t} fuzz_${t}.cpp replay_main.cpp)
    endif()
    target_link_libraries(fuzz_${t} PRIVATE ${libs_${t}})
    target_include_directories(fuzz_${t} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
    add_dependencies(fuzz_targets fuzz_${t})
  endforeach()
  return()
endif()

# Off by default (every build would compile the readers a second time, with sanitizers); the CI
# script scripts/run-tests.sh turns it on.
option(FLEXFLIGHT_SANITIZER_REPLAY "Replay the fuzz corpora under ASan + UBSan in ctest (sub-build build/fuzz-replay)" OFF)
if(NOT FLEXFLIGHT_SANITIZER_REPLAY)
  return()
endif()
include(ExternalProject)
set(san "-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer")
set(replay_dir ${CMAKE_BINARY_DIR}/fuzz-replay)
# -O0 -g1: the replay runs a few hundred inputs, so compile time is what counts; line tables
# still put file:line in sanitizer reports.
ExternalProject_Add(fuzz_replay
  SOURCE_DIR ${PROJECT_SOURCE_DIR}
  BINARY_DIR ${replay_dir}
  CMAKE_ARGS -DCMAKE_BUILD_TYPE=Sanitize -DFLEXFLIGHT_BUILD_TESTS=OFF -DFLEXFLIGHT_BUILD_BENCH=OFF
             -DFLEXFLIGHT_FUZZ_TARGETS=ON -DFLEXFLIGHT_FUZZ_ENGINE=replay
             -DCMAKE_C_COMPILER=${CMAKE_C_COMPILER} -DCMAKE_CXX_COMPILER=${CMAKE_CXX_COMPILER}
             -DCMAKE_C_COMPILER_LAUNCHER=${CMAKE_C_COMPILER_LAUNCHER}
             -DCMAKE_CXX_COMPILER_LAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER}
             "-DCMAKE_C_FLAGS=-O0 -g1 ${san}" "-DCMAKE_CXX_FLAGS=-O0 -g1 ${san}"
             "-DCMAKE_EXE_LINKER_FLAGS=${san}" "-DCMAKE_SHARED_LINKER_FLAGS=${san}"
             "-DCMAKE_MODULE_LINKER_FLAGS=${san}"
  BUILD_COMMAND ${CMAKE_COMMAND} --build ${replay_dir} --target fuzz_targets
  INSTALL_COMMAND ""
  BUILD_ALWAYS ON)
foreach(t ${fuzz_targets})
  add_test(NAME fuzz.replay.${t} COMMAND ${replay_dir}/tests/fuzz/fuzz_${t} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${t})
  set_tests_properties(fuzz.replay.${t} PROPERTIES LABELS "fuzz;sanitizer" TIMEOUT 120
    ENVIRONMENT "ASAN_OPTIONS=abort_on_error=1:detect_leaks=1;UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1")
endforeach()
