fpas_add_test(render_test SOURCES render_test.cpp DEPS fpas::render LABEL unit)
