fpas_add_test(lidar_test SOURCES lidar_test.cpp DEPS fpas::sim LABEL unit)
fpas_add_test(physics_world_test SOURCES physics_world_test.cpp DEPS fpas::sim LABEL unit)
fpas_add_test(spawn_test SOURCES spawn_test.cpp DEPS fpas::vehicles LABEL unit TIMEOUT 300)
fpas_add_test(aede_roots_test SOURCES aede_roots_test.cpp DEPS fpas::sim LABEL unit)
