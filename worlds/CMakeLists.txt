fpas_add_module(worlds
  SOURCES src/world_spec.cpp src/registry.cpp src/flat_world.cpp
  PUBLIC_DEPS fpas::common)
