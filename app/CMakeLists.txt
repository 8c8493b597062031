# The closed loops and their file formats, as a library the tests can drive.
fpas_add_module(app
  SOURCES src/sim_rig.cpp src/drive_episode.cpp src/episode.cpp src/frame_state.cpp src/frame_renderer.cpp
          src/episode_video.cpp src/episode_log.cpp src/io.cpp src/world_loader.cpp
          src/bench/sweep.cpp src/bench/child_process.cpp src/bench/sweep_runner.cpp src/bench/episode_records.cpp
          src/bench/paper_numbers.cpp src/bench/report.cpp src/bench/report_format.cpp
  PUBLIC_DEPS fpas::render fpas::planner fpas::vehicles fpas::sim fpas::worlds fpas::common
  PRIVATE_DEPS nlohmann_json::nlohmann_json ZLIB::ZLIB)

# The fpas command line: one source file per command, registered in main.cpp.
add_executable(fpas
  src/main.cpp
  src/drive_command.cpp
  src/run_command.cpp
  src/plot_command.cpp
  src/render_command.cpp
  src/world_command.cpp
  src/world_source.cpp
  src/bench_command.cpp
  src/bench_progress.cpp
  src/report_command.cpp)
target_link_libraries(fpas PRIVATE fpas::app CLI11::CLI11 nlohmann_json::nlohmann_json PkgConfig::CAIRO)
fpas_set_warnings(fpas)

# bench.json records which fpas ran a sweep: `git describe` of the source tree, refreshed at every
# build (the header is rewritten only when the description changes).
set(FPAS_GENERATED_DIR ${CMAKE_BINARY_DIR}/generated)
add_custom_target(fpas_git_describe
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUT=${FPAS_GENERATED_DIR}/fpas_git_describe.h
          -P ${PROJECT_SOURCE_DIR}/cmake/FpasGitDescribe.cmake
  BYPRODUCTS ${FPAS_GENERATED_DIR}/fpas_git_describe.h
  VERBATIM)
add_dependencies(fpas fpas_git_describe)
target_include_directories(fpas PRIVATE ${FPAS_GENERATED_DIR})
