# The fpas command line: one source file per command, registered in main.cpp.
add_executable(fpas
  src/main.cpp
  src/world_command.cpp
  src/world_source.cpp)
target_link_libraries(fpas PRIVATE fpas::common fpas::worlds CLI11::CLI11 PkgConfig::CAIRO)
fpas_set_warnings(fpas)
