cmake_minimum_required(VERSION 3.16)
project(tacsim VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(TACSIM_BUILD_TESTS "Build the tests" ON)
option(TACSIM_BUILD_RENDER "Build off-screen rendering and the viewer (GL)" ON)
option(TACSIM_WERROR "Treat warnings as errors" OFF)
option(TACSIM_BUILD_BENCHMARKS "Build the Google Benchmark targets in bench/ (if found)" ON)
option(TACSIM_BUILD_FUZZERS "Build the libFuzzer targets in fuzz/ (clang only; scripts/fuzz)" OFF)

option(TACSIM_ONBOARD_ONLY
       "Only the onboard libraries (core, estimator, control, onboard) and their CMake package, for a companion computer: Eigen only, no MuJoCo, yaml-cpp or GL"
       OFF)

option(TACSIM_TEST_DEFECTS
       "Compile in the mutation check's deliberate defects (src/core/test_defect.h), switched by the TACSIM_TEST_DEFECT environment variable: a test build only (scripts/setup configures build/ so); never ship it"
       OFF)

list(APPEND CMAKE_MODULE_PATH "${PROJECT_SOURCE_DIR}/cmake")
include(TacsimWarnings)
include(TacsimParams)  # the parameter headers, generated from their schemas (tools/param_gen)

# one definition for every target of the tree, so no two translation units disagree on the hooks;
# a directory property, not a usage requirement: the exported package never carries it
if(TACSIM_TEST_DEFECTS)
  add_compile_definitions(TACSIM_TEST_DEFECTS=1)
  message(STATUS "TACSIM_TEST_DEFECTS=ON: a test build with the mutation check's defect hooks "
                 "(do not install or ship it)")
endif()

if(TACSIM_ONBOARD_ONLY)
  find_package(Eigen3 3.3 REQUIRED NO_MODULE)
  add_subdirectory(src/core)
  add_subdirectory(src/estimator)
  add_subdirectory(src/control)
  add_subdirectory(src/onboard)
  include(TacsimInstall)
  return()
endif()

include(TacsimDependencies)
include(TacsimSanitizers)  # TACSIM_SANITIZE, and the instrumentation TACSIM_BUILD_FUZZERS needs

add_subdirectory(src/core)
add_subdirectory(src/estimator)
add_subdirectory(src/control)
add_subdirectory(src/onboard)
add_subdirectory(src/sensors)
add_subdirectory(src/metrics)
add_subdirectory(src/scenario)
add_subdirectory(src/faults)
add_subdirectory(src/sim)
add_subdirectory(src/rosbag)
if(TACSIM_BUILD_RENDER)
  add_subdirectory(src/render)
endif()
add_subdirectory(src/campaign)
add_subdirectory(src/app)
if(TACSIM_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()
include(TacsimInstall)  # cmake --install, the build tree's share/tacsim, find_package(tacsim)

if(TACSIM_BUILD_TESTS)
  enable_testing()
  include(TacsimTesting)
  add_subdirectory(tests)
endif()

# per-component benchmarks (Debian libbenchmark-dev); after enable_testing(): each is also a ctest
if(TACSIM_BUILD_BENCHMARKS)
  find_package(benchmark QUIET)
  if(benchmark_FOUND)
    add_subdirectory(bench)
  else()
    message(STATUS "Google Benchmark not found: bench/ is not built (apt install libbenchmark-dev)")
  endif()
endif()
