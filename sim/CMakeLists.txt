fpas_add_module(sim
  SOURCES src/physics_world.cpp src/static_geometry.cpp src/lidar.cpp src/ground.cpp src/contact_monitor.cpp src/clearance_probe.cpp
  PUBLIC_DEPS fpas::worlds fpas::common PkgConfig::BULLET Threads::Threads)
