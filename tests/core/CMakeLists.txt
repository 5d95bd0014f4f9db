# Plugins made only for the registry tests (tuner_test_plugin, tests/CMakeLists.txt): good ones,
# a duplicate, and one of each kind of broken plugin.
tuner_test_plugin(echo folder_a test_plugins/echo_controller.cpp)
tuner_test_plugin(echo-copy folder_b test_plugins/echo_copy.cpp)
tuner_test_plugin(wrong-api folder_bad test_plugins/wrong_api.cpp)
tuner_test_plugin(unknown-kind folder_bad test_plugins/unknown_kind.cpp)
tuner_test_plugin(throwing folder_bad test_plugins/throwing_factory.cpp)
tuner_test_plugin(mislabelled folder_bad test_plugins/mislabelled.cpp)
tuner_test_plugin(no-entry folder_bad test_plugins/no_entry.cpp)
tuner_test_plugin(empty-factory folder_bad test_plugins/empty_factory.cpp)
tuner_test_plugin(no-controller folder_bad test_plugins/no_controller.cpp)
tuner_test_plugin(log-zero folder_bad test_plugins/log_zero.cpp)

tuner_add_gtest(core_tests
  metrics_test.cpp episode_test.cpp objective_test.cpp registry_test.cpp evaluator_test.cpp
  format_test.cpp constraint_test.cpp search_space_test.cpp run_warnings_test.cpp
  batch_check_test.cpp progress_line_test.cpp option_table_test.cpp metric_table_test.cpp
  problem_description_test.cpp operating_point_test.cpp task_order_test.cpp
  request_values_test.cpp simulate_request_test.cpp tune_request_test.cpp tune_plan_test.cpp)
target_compile_definitions(core_tests PRIVATE
  TEST_PLUGIN_FOLDER="${CMAKE_CURRENT_BINARY_DIR}")
target_link_libraries(core_tests PRIVATE tuner::engine tuner_cli TBB::tbb)  # a test runs a slice on its own arena
add_dependencies(core_tests ${TEST_PLUGINS})

# The evaluator's tests alone, for ThreadSanitizer (tools/ci/sanitizers.sh): built on request
# only, so that job needs neither the plugins nor the rest of the suite. ctest runs the same tests
# from core_tests.
add_executable(evaluator_tests EXCLUDE_FROM_ALL evaluator_test.cpp)
target_link_libraries(evaluator_tests PRIVATE tuner::core_internal GTest::gtest_main TBB::tbb)
target_include_directories(evaluator_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)

# The core split: three libraries, each with its own version, the contract exporting none of the
# support libraries' code (tests/core/check_library_layout.py).
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME library_layout
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_library_layout.py
          $<TARGET_FILE:tuner_core> $<TARGET_FILE:tuner_swarm> $<TARGET_FILE:tuner_control>
          ${TUNER_API_VERSION} ${TUNER_SWARM_SOVERSION} ${TUNER_CONTROL_SOVERSION})
