# Plugins made only for the registry tests, each in a folder of its own (never the real plugin
# folder): good ones, a duplicate, and one of each kind of broken plugin.
function(tuner_test_plugin name folder source)
  add_library(${name} MODULE ${source})
  target_link_libraries(${name} PRIVATE tuner::core)
  set_target_properties(${name} PROPERTIES PREFIX "" OUTPUT_NAME "tuner-${name}"
    CXX_VISIBILITY_PRESET hidden LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/${folder})
  list(APPEND TEST_PLUGINS ${name})
  set(TEST_PLUGINS ${TEST_PLUGINS} PARENT_SCOPE)
endfunction()

tuner_test_plugin(echo folder_a test_plugins/echo_controller.cpp)
tuner_test_plugin(echo-copy folder_b test_plugins/echo_copy.cpp)
tuner_test_plugin(wrong-api folder_bad test_plugins/wrong_api.cpp)
tuner_test_plugin(unknown-kind folder_bad test_plugins/unknown_kind.cpp)
tuner_test_plugin(throwing folder_bad test_plugins/throwing_factory.cpp)
tuner_test_plugin(mislabelled folder_bad test_plugins/mislabelled.cpp)
tuner_test_plugin(no-entry folder_bad test_plugins/no_entry.cpp)
tuner_test_plugin(empty-factory folder_bad test_plugins/empty_factory.cpp)
tuner_test_plugin(no-controller folder_bad test_plugins/no_controller.cpp)

tuner_add_gtest(core_tests
  metrics_test.cpp episode_test.cpp objective_test.cpp registry_test.cpp evaluator_test.cpp
  format_test.cpp)
target_compile_definitions(core_tests PRIVATE
  TEST_PLUGIN_FOLDER="${CMAKE_CURRENT_BINARY_DIR}")
target_link_libraries(core_tests PRIVATE tuner_app)
add_dependencies(core_tests ${TEST_PLUGINS})
