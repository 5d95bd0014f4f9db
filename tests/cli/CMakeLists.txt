# Bad input is tested from the table in docs/errors.md (tests/errors), not here.
tuner_add_gtest(cli_tests cli_test.cpp resume_test.cpp constraint_warm_start_test.cpp)
target_link_libraries(cli_tests PRIVATE nlohmann_json::nlohmann_json)
add_dependencies(cli_tests tuner)
