fpas_add_test(io_test SOURCES io_test.cpp DEPS fpas::app LABEL unit)
fpas_add_test(drive_test SOURCES drive_test.cpp DEPS fpas::app LABEL loop)
fpas_add_test(episode_test SOURCES episode_test.cpp DEPS fpas::app nlohmann_json::nlohmann_json LABEL loop TIMEOUT 600)
fpas_add_test(closed_loop_worlds_test SOURCES closed_loop_worlds_test.cpp DEPS fpas::app LABEL loop TIMEOUT 900)
