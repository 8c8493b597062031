fpas_add_test(render_test SOURCES render_test.cpp DEPS fpas::render LABEL unit)
fpas_add_test(plot_test SOURCES plot_test.cpp DEPS fpas::render PkgConfig::CAIRO LABEL unit)
