fpas_add_test(world_spec_test SOURCES world_spec_test.cpp DEPS fpas::worlds LABEL unit)
