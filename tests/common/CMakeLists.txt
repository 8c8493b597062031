fpas_add_test(common_test SOURCES common_test.cpp DEPS fpas::common LABEL unit)
