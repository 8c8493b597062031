add_test(NAME cli_test COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.sh $<TARGET_FILE:fpas> ${PROJECT_SOURCE_DIR})
set_tests_properties(cli_test PROPERTIES LABELS loop TIMEOUT 300)
# The CI smoke sweep (fpas bench + fpas report on forest-small, 1 seed) and the sweep's failure paths.
add_test(NAME bench_smoke_test COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/bench_smoke_test.sh $<TARGET_FILE:fpas>)
set_tests_properties(bench_smoke_test PROPERTIES LABELS loop TIMEOUT 900)
# The shape rules of app/ (scripts/check-app-shape.sh): file and function sizes, rooms' includes.
add_test(NAME app_shape_test COMMAND ${PROJECT_SOURCE_DIR}/scripts/check-app-shape.sh)
set_tests_properties(app_shape_test PROPERTIES LABELS unit TIMEOUT 60)
# Hostile input by category (every file format, every kind of option): exit 2, a message naming
# the source and value, within time and memory budgets, nothing left behind (~8 s).
add_test(NAME hostile_input_test COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/hostile_input_test.sh $<TARGET_FILE:fpas> ${PROJECT_SOURCE_DIR})
set_tests_properties(hostile_input_test PROPERTIES LABELS unit TIMEOUT 300)
