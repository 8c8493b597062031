fpas_add_test(lidar_test SOURCES lidar_test.cpp DEPS fpas::sim LABEL unit)
fpas_add_test(physics_world_test SOURCES physics_world_test.cpp DEPS fpas::sim LABEL unit)
fpas_add_test(contact_monitor_test SOURCES contact_monitor_test.cpp DEPS fpas::sim LABEL unit)
