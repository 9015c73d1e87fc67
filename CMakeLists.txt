cmake_minimum_required(VERSION 3.20)
project(FlexFlight VERSION 0.1.0 LANGUAGES C CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
# Everything may end up inside an FMU's shared object.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
add_compile_options(-Wall -Wextra)

option(FLEXFLIGHT_BUILD_TESTS "Build the test suite" ON)
option(FLEXFLIGHT_BUILD_BENCH "Build the benchmarks" ON)
# Only the readers and their fuzz targets (tests/fuzz), for a sanitizer or libFuzzer build.
option(FLEXFLIGHT_FUZZ_TARGETS "Build the fuzz targets of the input readers (tests/fuzz)" OFF)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(Dependencies)
include(FMU)

set(FLEXFLIGHT_FMU_DIR ${CMAKE_BINARY_DIR}/fmus)
set(FLEXFLIGHT_SCHEMA_DIR ${CMAKE_CURRENT_SOURCE_DIR}/fmi2/schema)

if(FLEXFLIGHT_BUILD_TESTS)
  enable_testing()
endif()

add_subdirectory(common)
add_subdirectory(fmi2)
add_subdirectory(modal)
add_subdirectory(fmu_flight)
add_subdirectory(fmu_structure)
add_subdirectory(fmu_aero)
add_subdirectory(master)
if(FLEXFLIGHT_BUILD_TESTS)
  add_subdirectory(tests)
elseif(FLEXFLIGHT_FUZZ_TARGETS)
  add_subdirectory(tests/fuzz)
endif()
if(FLEXFLIGHT_BUILD_BENCH AND benchmark_FOUND)
  add_subdirectory(bench)
endif()
