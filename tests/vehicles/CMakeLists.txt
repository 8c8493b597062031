fpas_add_test(pure_pursuit_test SOURCES pure_pursuit_test.cpp DEPS fpas::vehicles LABEL unit)
fpas_add_test(vehicle_test SOURCES vehicle_test.cpp DEPS fpas::app LABEL loop)
fpas_add_test(motion_guard_test SOURCES motion_guard_test.cpp DEPS fpas::vehicles LABEL unit)
