# Where all modules meet, in rooms with one job each (docs/architecture.md). Each room is a library
# whose include/ holds only its own headers, so a room can include another only by linking it:
#
#   harness  the closed loop: SimRig, RunDrive, RunEpisode          -> planner, vehicles, sim, worlds
#   records  the run folder: the one writer and reader of its files -> harness
#   film     frames of episodes, their renderer, video, episode log -> harness, render
#   sweep    fpas bench and fpas report (runs read through records)  -> records
#   cli      the fpas executable: parse and print only               -> every room
function(fpas_add_room name)
  cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC_DEPS;PRIVATE_DEPS" ${ARGN})
  add_library(fpas_${name} STATIC ${ARG_SOURCES})
  add_library(fpas::${name} ALIAS fpas_${name})
  target_include_directories(fpas_${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/${name}/include)
  target_link_libraries(fpas_${name} PUBLIC ${ARG_PUBLIC_DEPS} PRIVATE ${ARG_PRIVATE_DEPS})
  fpas_set_warnings(fpas_${name})
endfunction()

fpas_add_room(harness
  SOURCES harness/src/sim_rig.cpp harness/src/closed_loop.cpp harness/src/pose_estimator.cpp harness/src/drive.cpp
          harness/src/episode.cpp harness/src/process_memory.cpp harness/src/grid_footprint_map.cpp
  PUBLIC_DEPS fpas::planner fpas::vehicles fpas::sim fpas::worlds fpas::common)
fpas_add_room(records
  SOURCES records/src/files.cpp records/src/json_file.cpp records/src/metrics.cpp records/src/run_folder.cpp
          records/src/version.cpp
  PUBLIC_DEPS fpas::harness nlohmann_json::nlohmann_json)
fpas_add_room(film
  SOURCES film/src/frame_state.cpp film/src/frame_renderer.cpp film/src/episode_video.cpp film/src/episode_log.cpp
          film/src/episode_log_encode.cpp film/src/episode_log_decode.cpp film/src/zlib_stream.cpp film/src/byte_codec.cpp
  PUBLIC_DEPS fpas::harness fpas::render
  PRIVATE_DEPS ZLIB::ZLIB)
fpas_add_room(sweep
  SOURCES sweep/src/sweep.cpp sweep/src/child_process.cpp sweep/src/sweep_runner.cpp sweep/src/episode_status.cpp
          sweep/src/paper_numbers.cpp sweep/src/report.cpp sweep/src/report_format.cpp sweep/src/suite.cpp
  PUBLIC_DEPS fpas::records
  PRIVATE_DEPS nlohmann_json::nlohmann_json yaml-cpp)

# Every room, for the tests that drive the app as a whole.
add_library(fpas_app INTERFACE)
add_library(fpas::app ALIAS fpas_app)
target_link_libraries(fpas_app INTERFACE fpas::harness fpas::records fpas::film fpas::sweep)

# The fpas command line: one source file per command, registered in main.cpp.
add_executable(fpas
  cli/main.cpp
  cli/drive_command.cpp
  cli/run_command.cpp
  cli/plot_command.cpp
  cli/render_command.cpp
  cli/world_command.cpp
  cli/world_options.cpp
  cli/bench_command.cpp
  cli/bench_progress.cpp
  cli/report_command.cpp
  cli/option_fields.cpp)
target_link_libraries(fpas PRIVATE fpas::app CLI11::CLI11 nlohmann_json::nlohmann_json PkgConfig::CAIRO)
fpas_set_warnings(fpas)

# fpas --version, bench.json, metrics.json and run.json record which fpas ran: `git describe` of
# the source tree, refreshed at every build (the header is rewritten only when it changes).
set(FPAS_GENERATED_DIR ${CMAKE_BINARY_DIR}/generated)
add_custom_target(fpas_git_describe
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUT=${FPAS_GENERATED_DIR}/fpas_git_describe.h
          -P ${PROJECT_SOURCE_DIR}/cmake/FpasGitDescribe.cmake
  BYPRODUCTS ${FPAS_GENERATED_DIR}/fpas_git_describe.h
  VERBATIM)
add_dependencies(fpas_records fpas_git_describe)
target_include_directories(fpas_records PRIVATE ${FPAS_GENERATED_DIR})
target_compile_definitions(fpas_records PRIVATE FPAS_VERSION="${PROJECT_VERSION}")
