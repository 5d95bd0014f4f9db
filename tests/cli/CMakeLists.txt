tuner_add_gtest(cli_tests cli_test.cpp bad_input_test.cpp)
target_link_libraries(cli_tests PRIVATE nlohmann_json::nlohmann_json)
add_dependencies(cli_tests tuner)
