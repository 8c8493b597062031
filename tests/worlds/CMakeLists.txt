fpas_add_test(world_spec_test SOURCES world_spec_test.cpp DEPS fpas::worlds LABEL unit)
fpas_add_test(importers_test SOURCES importers_test.cpp DEPS fpas::worlds LABEL unit)
fpas_add_test(ground_truth_test SOURCES ground_truth_test.cpp DEPS fpas::worlds LABEL unit)
fpas_add_test(procedural_test SOURCES procedural_test.cpp DEPS fpas::worlds LABEL unit)
fpas_add_test(aede_test SOURCES aede_test.cpp DEPS fpas::worlds LABEL unit)
fpas_add_test(bad_input_test SOURCES bad_input_test.cpp DEPS fpas::worlds LABEL unit)

# The CLI end to end: `world show` prints the legs, bad input exits 2, `world export` writes a PNG.
set(WORLD_DATA ${CMAKE_CURRENT_SOURCE_DIR}/data)
add_test(NAME cli_world_show COMMAND fpas world show ${WORLD_DATA}/tiny.yaml)
set_tests_properties(cli_world_show PROPERTIES LABELS unit
  PASS_REGULAR_EXPRESSION "leg 2 goal 1 -> goal 2: 10.00 m \\(straight line 10.00 m\\)")
add_test(NAME cli_world_bad_input COMMAND sh -c "\"$0\" world show \"$1\"; test $? -eq 2" $<TARGET_FILE:fpas> ${WORLD_DATA}/bad_syntax.yaml)
set_tests_properties(cli_world_bad_input PROPERTIES LABELS unit)
add_test(NAME cli_world_export COMMAND sh -c "rm -f world_export.png && \"$0\" world export \"$1\" --png world_export.png --size 200 && test -s world_export.png"
         $<TARGET_FILE:fpas> ${WORLD_DATA}/tiny.yaml)
set_tests_properties(cli_world_export PROPERTIES LABELS unit)
