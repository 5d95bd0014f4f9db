# The SDK as a user gets it: install this build to a fresh prefix, then use only that prefix.
# Scripts run with no LD_LIBRARY_PATH and no TUNER_PLUGIN_PATH (sdk_common.cmake), so the RPATHs
# and the installed plugin folder are what is tested.
set(sdk_work ${CMAKE_CURRENT_BINARY_DIR}/work)
set(sdk_prefix ${sdk_work}/prefix)
set(sdk_args -DSDK_PREFIX=${sdk_prefix} -DSDK_WORK=${sdk_work} -DSDK_LIBDIR=${CMAKE_INSTALL_LIBDIR})

add_test(NAME sdk.install COMMAND ${CMAKE_COMMAND} ${sdk_args} -DSDK_BUILD_DIR=${CMAKE_BINARY_DIR}
  -DSDK_SOURCE_DIR=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/install_prefix.cmake)
set_tests_properties(sdk.install PROPERTIES FIXTURES_SETUP tuner_sdk_prefix TIMEOUT 60)

add_test(NAME sdk.bundled_plugins COMMAND ${CMAKE_COMMAND} ${sdk_args}
  -P ${CMAKE_CURRENT_SOURCE_DIR}/bundled_plugins.cmake)

foreach(example pid_controller random_search mass_spring_damper)
  add_test(NAME sdk.example.${example} COMMAND ${CMAKE_COMMAND} ${sdk_args}
    -DSDK_EXAMPLE_SOURCE=${PROJECT_SOURCE_DIR}/examples/${example}
    "-DSDK_GENERATOR=${CMAKE_GENERATOR}" -DSDK_CXX_COMPILER=${CMAKE_CXX_COMPILER}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/example.cmake)
endforeach()
# A 6-state plant of the tests' own, built and tuned as the example plant is.
add_test(NAME sdk.six_state_plant COMMAND ${CMAKE_COMMAND} ${sdk_args}
  -DSDK_EXAMPLE_SOURCE=${CMAKE_CURRENT_SOURCE_DIR}/six_state_plant
  "-DSDK_GENERATOR=${CMAKE_GENERATOR}" -DSDK_CXX_COMPILER=${CMAKE_CXX_COMPILER}
  -P ${CMAKE_CURRENT_SOURCE_DIR}/example.cmake)
# Every installed header compiles alone against the prefix (none needs an uninstalled one).
add_test(NAME sdk.installed_headers COMMAND ${CMAKE_COMMAND} ${sdk_args}
  "-DSDK_GENERATOR=${CMAKE_GENERATOR}" -DSDK_CXX_COMPILER=${CMAKE_CXX_COMPILER}
  -P ${CMAKE_CURRENT_SOURCE_DIR}/installed_headers.cmake)
set_tests_properties(sdk.bundled_plugins sdk.example.pid_controller sdk.example.random_search
  sdk.example.mass_spring_damper sdk.six_state_plant
  PROPERTIES FIXTURES_REQUIRED tuner_sdk_prefix TIMEOUT 120)
# Some 35 compilations, a few of them of Eigen.
set_tests_properties(sdk.installed_headers
  PROPERTIES FIXTURES_REQUIRED tuner_sdk_prefix TIMEOUT 300)

if(TUNER_PYTHON_MODULE)
  add_test(NAME sdk.python_module COMMAND ${CMAKE_COMMAND} ${sdk_args}
    -DSDK_PYTHON=${Python3_EXECUTABLE} -DSDK_PYTHON_DIR=${TUNER_PYTHON_INSTALL_DIR}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/python_module.cmake)
  set_tests_properties(sdk.python_module PROPERTIES FIXTURES_REQUIRED tuner_sdk_prefix TIMEOUT 120)
endif()
