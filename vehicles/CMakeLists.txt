# pure_pursuit, motion_guard and speed_controller are plain geometry and control; only raycast_vehicle sees Bullet.
fpas_add_module(vehicles
  SOURCES src/vehicle_params.cpp src/raycast_vehicle.cpp src/speed_controller.cpp src/pure_pursuit.cpp src/motion_guard.cpp
  PUBLIC_DEPS fpas::sim fpas::common)
