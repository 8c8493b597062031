# The fuzz targets (docs/hardening.md): one LLVMFuzzerTestOneInput per reader of a file format,
# in <target>_fuzz.cpp, built two ways from the same sources:
#   - FPAS_FUZZ=ON (clang): fuzz_<target>, a libFuzzer executable (scripts/fuzz.sh runs them);
#   - otherwise (every normal and sanitizer build): fuzz_replay_<target>, linked with replay_main.cpp,
#     which runs every committed input of corpus/<target> and regressions/<target> once; one ctest
#     test per target (label unit), so CI replays the corpora in each build.

# fpas_add_fuzz_target(NAME DEPS ...)
function(fpas_add_fuzz_target name)
  cmake_parse_arguments(ARG "" "" "DEPS" ${ARGN})
  if(FPAS_FUZZ)
    set(exe fuzz_${name})
    add_executable(${exe} ${name}_fuzz.cpp fuzz_support.cpp)
    target_link_options(${exe} PRIVATE -fsanitize=fuzzer)
    add_dependencies(fpas_fuzz ${exe})
  else()
    set(exe fuzz_replay_${name})
    add_executable(${exe} ${name}_fuzz.cpp fuzz_support.cpp replay_main.cpp)
    add_test(NAME ${exe} COMMAND ${exe} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name} ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name})
    set_tests_properties(${exe} PROPERTIES LABELS unit TIMEOUT 300)
  endif()
  target_link_libraries(${exe} PRIVATE ${ARG_DEPS})
  fpas_set_warnings(${exe})
endfunction()

if(FPAS_FUZZ)
  add_custom_target(fpas_fuzz)  # every libFuzzer executable, and only the libraries they need
endif()

fpas_add_fuzz_target(world_yaml DEPS fpas::worlds)
fpas_add_fuzz_target(sdf DEPS fpas::worlds)
fpas_add_fuzz_target(movingai_map DEPS fpas::worlds)
fpas_add_fuzz_target(movingai_scen DEPS fpas::worlds)
fpas_add_fuzz_target(mrpb_config DEPS fpas::worlds)
fpas_add_fuzz_target(ros_map DEPS fpas::worlds)
fpas_add_fuzz_target(episode_log DEPS fpas::film ZLIB::ZLIB)
fpas_add_fuzz_target(suite DEPS fpas::sweep fpas::worlds)
