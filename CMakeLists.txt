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
# docs/hardening.md: scripts/sanitize.sh builds with FPAS_SANITIZE=ON into build-asan, scripts/fuzz.sh
# with FPAS_FUZZ=ON (clang) into build-fuzz.
option(FPAS_SANITIZE "Build everything with AddressSanitizer + UndefinedBehaviorSanitizer (UBSan findings abort)" OFF)
option(FPAS_FUZZ "Build the libFuzzer executables of fuzz/ (clang only; ASan + UBSan included)" OFF)

set(FPAS_SANITIZER_FLAGS -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
if(FPAS_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "FPAS_FUZZ=ON needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++-14")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link ${FPAS_SANITIZER_FLAGS})
  add_link_options(-fsanitize=address,undefined)
elseif(FPAS_SANITIZE)
  add_compile_options(${FPAS_SANITIZER_FLAGS})
  add_link_options(-fsanitize=address,undefined)
endif()

include(cmake/FpasTargets.cmake)
include(cmake/FpasDependencies.cmake)

if(FPAS_BUILD_TESTS)
  enable_testing()
endif()

# ctest in a sanitizer build runs with the options of tools/sanitizers/options.sh (the ones
# scripts/sanitize.sh exports), unless the caller's environment already sets them.
if(FPAS_SANITIZE AND FPAS_BUILD_TESTS)
  set(options_file ${PROJECT_SOURCE_DIR}/tools/sanitizers/options.sh)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${options_file})
  file(STRINGS ${options_file} lines REGEX "^export [A-Z]+_OPTIONS=\"")
  set(env_script "")
  foreach(line IN LISTS lines)
    string(REGEX REPLACE "^export ([A-Z]+_OPTIONS)=\"(.*)\"$" "\\1;\\2" pair "${line}")
    list(GET pair 0 name)
    list(GET pair 1 value)
    string(REPLACE "\${FPAS_ROOT}" "${PROJECT_SOURCE_DIR}" value "${value}")
    string(APPEND env_script "if(NOT DEFINED ENV{${name}})\n  set(ENV{${name}} \"${value}\")\nendif()\n")
  endforeach()
  file(WRITE ${CMAKE_BINARY_DIR}/sanitizer_env.cmake "${env_script}")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${CMAKE_BINARY_DIR}/sanitizer_env.cmake)
endif()

# Modules, in dependency order (arrows point down only; see docs/architecture.md).
add_subdirectory(common)
add_subdirectory(planner)
add_subdirectory(worlds)
add_subdirectory(sim)
add_subdirectory(vehicles)
add_subdirectory(render)
add_subdirectory(app)
# The fuzz targets: libFuzzer executables with FPAS_FUZZ, otherwise their corpus replay (ctest).
add_subdirectory(fuzz)

if(FPAS_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(FPAS_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
