fpas_add_module(common
  SOURCES src/stats.cpp src/geometry.cpp
  PUBLIC_DEPS Eigen3::Eigen)
