# The closed loops and their file formats, as a library the tests can drive.
fpas_add_module(app
  SOURCES src/sim_rig.cpp src/drive_episode.cpp src/episode.cpp src/episode_video.cpp src/io.cpp
  PUBLIC_DEPS fpas::render fpas::planner fpas::vehicles fpas::sim fpas::worlds fpas::common
  PRIVATE_DEPS nlohmann_json::nlohmann_json)

# The fpas command line: one source file per command, registered in main.cpp.
add_executable(fpas
  src/main.cpp
  src/drive_command.cpp
  src/run_command.cpp
  src/plot_command.cpp
  src/world_command.cpp
  src/world_source.cpp)
target_link_libraries(fpas PRIVATE fpas::app CLI11::CLI11 nlohmann_json::nlohmann_json PkgConfig::CAIRO)
fpas_set_warnings(fpas)
