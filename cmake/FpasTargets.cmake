# Helpers shared by every module: one library target per module, warnings on everywhere.

function(fpas_set_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor
                                           -Wold-style-cast -Woverloaded-virtual)
  if(FPAS_WARNINGS_AS_ERRORS)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()

# fpas_add_module(NAME SOURCES ... [PUBLIC_DEPS ...] [PRIVATE_DEPS ...])
# Creates the library target fpas_<NAME> with include/ as its public include directory.
function(fpas_add_module name)
  cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC_DEPS;PRIVATE_DEPS" ${ARGN})
  add_library(fpas_${name} STATIC ${ARG_SOURCES})
  add_library(fpas::${name} ALIAS fpas_${name})
  target_include_directories(fpas_${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
  target_link_libraries(fpas_${name} PUBLIC ${ARG_PUBLIC_DEPS} PRIVATE ${ARG_PRIVATE_DEPS})
  fpas_set_warnings(fpas_${name})
endfunction()

# fpas_add_test(NAME SOURCES ... DEPS ... LABEL unit|loop [TIMEOUT seconds])
# One GoogleTest executable registered with CTest under the given label.
function(fpas_add_test name)
  cmake_parse_arguments(ARG "" "LABEL;TIMEOUT" "SOURCES;DEPS" ${ARGN})
  if(NOT ARG_LABEL)
    message(FATAL_ERROR "fpas_add_test(${name}): LABEL unit|loop is required")
  endif()
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 300)
  endif()
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} GTest::gtest GTest::gmock GTest::gtest_main)
  fpas_set_warnings(${name})
  # The AEDE data lives beside the project (../shared); tests skip when it is absent.
  target_compile_definitions(${name} PRIVATE
    FPAS_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    FPAS_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared")
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES LABELS ${ARG_LABEL} TIMEOUT ${ARG_TIMEOUT})
endfunction()
