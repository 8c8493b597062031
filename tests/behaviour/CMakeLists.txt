# The behaviour fixture (README.md here): the CI set of seed-1 episodes, compared bit for bit.
add_executable(fpas_fixture_digest fixture_digest.cpp)
target_link_libraries(fpas_fixture_digest PRIVATE nlohmann_json::nlohmann_json ZLIB::ZLIB)
add_test(NAME behaviour_fixture_test
         COMMAND ${PROJECT_SOURCE_DIR}/scripts/behaviour-fixture.sh --fpas $<TARGET_FILE:fpas>
                 --digest $<TARGET_FILE:fpas_fixture_digest> --jobs 2)
set_tests_properties(behaviour_fixture_test PROPERTIES LABELS loop TIMEOUT 1200)
