fpas_add_test(lidar_test SOURCES lidar_test.cpp DEPS fpas::sim LABEL unit)
fpas_add_test(physics_world_test SOURCES physics_world_test.cpp DEPS fpas::sim LABEL unit)
