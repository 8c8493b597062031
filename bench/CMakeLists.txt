# Google Benchmark micro-benchmarks. Report medians: run with --benchmark_repetitions=5
# --benchmark_report_aggregates_only=true (docs/performance.md). Each is also registered in CTest
# as a short smoke run, so they keep compiling and running.
function(fpas_add_benchmark name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} benchmark::benchmark)
  fpas_set_warnings(${name})
  target_compile_definitions(${name} PRIVATE FPAS_SOURCE_DIR="${PROJECT_SOURCE_DIR}" FPAS_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared")
  if(FPAS_BUILD_TESTS)
    add_test(NAME ${name}_smoke COMMAND ${name} --benchmark_min_time=0.001)
    set_tests_properties(${name}_smoke PROPERTIES LABELS unit TIMEOUT 300)
  endif()
endfunction()

fpas_add_benchmark(bench_sim SOURCES bench_sim.cpp DEPS fpas::app)
fpas_add_benchmark(planner_bench SOURCES planner_bench.cpp DEPS fpas::planner_testing)
