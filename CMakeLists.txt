cmake_minimum_required(VERSION 3.25)
project(fpas VERSION 0.1.0 LANGUAGES CXX)

# Release by default: the closed loop and the benchmarks are meaningless in Debug.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

option(FPAS_WARNINGS_AS_ERRORS "Treat compiler warnings as errors (CI turns this on)" OFF)
option(FPAS_BUILD_TESTS "Build the GoogleTest suites" ON)
option(FPAS_BUILD_BENCHMARKS "Build the Google Benchmark micro-benchmarks" ON)

include(cmake/FpasTargets.cmake)
include(cmake/FpasDependencies.cmake)

if(FPAS_BUILD_TESTS)
  enable_testing()
endif()

# Modules, in dependency order (arrows point down only; see docs/architecture.md).
add_subdirectory(common)
add_subdirectory(planner)
add_subdirectory(worlds)
add_subdirectory(sim)
add_subdirectory(vehicles)
add_subdirectory(render)
add_subdirectory(app)

if(FPAS_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(FPAS_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
