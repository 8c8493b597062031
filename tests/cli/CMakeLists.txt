add_test(NAME cli_test COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.sh $<TARGET_FILE:fpas> ${PROJECT_SOURCE_DIR})
set_tests_properties(cli_test PROPERTIES LABELS loop TIMEOUT 300)
