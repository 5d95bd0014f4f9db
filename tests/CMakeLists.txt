find_package(GTest REQUIRED)
include(GoogleTest)

get_property(TUNER_ALL_PLUGINS GLOBAL PROPERTY TUNER_PLUGINS)

# tuner_add_gtest(NAME SOURCES...): one GoogleTest binary, each test a ctest entry. Tests find the
# build tree's plugins through TUNER_TEST_PLUGIN_DIR and the tuner binary through TUNER_TEST_BIN.
function(tuner_add_gtest name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE tuner::core_internal tuner::swarm tuner::control
    GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/tests)
  target_compile_definitions(${name} PRIVATE
    TUNER_TEST_PLUGIN_DIR="${TUNER_PLUGIN_OUTPUT_DIR}"
    TUNER_TEST_BIN="${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}/tuner"
    TUNER_TEST_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    TUNER_TEST_BINARY_DIR="${CMAKE_CURRENT_BINARY_DIR}")
  if(TUNER_ALL_PLUGINS)
    add_dependencies(${name} ${TUNER_ALL_PLUGINS})
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
endfunction()

# tuner_test_plugin(NAME FOLDER SOURCE): a plugin made only for tests, built into FOLDER under the
# current binary folder (never the real plugin folder), so a test loads it with --plugin-dir.
# Appends NAME to TEST_PLUGINS in the caller's scope.
function(tuner_test_plugin name folder source)
  add_library(${name} MODULE ${source})
  target_link_libraries(${name} PRIVATE tuner::core)
  set_target_properties(${name} PROPERTIES PREFIX "" OUTPUT_NAME "tuner-${name}"
    CXX_VISIBILITY_PRESET hidden LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/${folder})
  tuner_warnings(${name})
  list(APPEND TEST_PLUGINS ${name})
  set(TEST_PLUGINS ${TEST_PLUGINS} PARENT_SCOPE)
endfunction()

tuner_add_subfolders()
