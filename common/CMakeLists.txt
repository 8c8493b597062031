fpas_add_module(common
  SOURCES src/stats.cpp src/geometry.cpp src/occupancy_grid2.cpp src/names.cpp src/output_file.cpp src/input_file.cpp
  PUBLIC_DEPS Eigen3::Eigen)
