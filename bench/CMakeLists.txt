# Google Benchmark micro-benchmarks. Report medians: run with --benchmark_repetitions=5
# --benchmark_report_aggregates_only=true. A short smoke run is registered with CTest.
add_executable(planner_bench planner_bench.cpp)
target_link_libraries(planner_bench PRIVATE fpas::planner_testing benchmark::benchmark)
fpas_set_warnings(planner_bench)
if(FPAS_BUILD_TESTS)
  add_test(NAME planner_bench_smoke COMMAND planner_bench --benchmark_min_time=0.01)
  set_tests_properties(planner_bench_smoke PROPERTIES LABELS unit TIMEOUT 300)
endif()
