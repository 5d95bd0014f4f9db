# Our Riccati solver against scipy.linalg.solve_continuous_are on every plant plugin in the build
# (Debian's python3, which has SciPy; a python3 earlier on PATH may lack it).
add_executable(care_dump care_dump.cpp ${PROJECT_SOURCE_DIR}/plugins/lqr/lqr.cpp)
target_include_directories(care_dump PRIVATE ${PROJECT_SOURCE_DIR}/plugins/lqr)
target_link_libraries(care_dump PRIVATE tuner::core_internal tuner::control Eigen3::Eigen nlohmann_json::nlohmann_json)
get_property(care_plugins GLOBAL PROPERTY TUNER_PLUGINS)
if(care_plugins)
  add_dependencies(care_dump ${care_plugins})
endif()
# Every bundled plant must be among those compared: one that dropped out of the dump (its plugin
# not built, not loaded, or skipped) fails the test instead of leaving it green with fewer cases.
set(care_expected_plants)
foreach(plant twsb cartpole dc-motor double-cartpole)
  list(APPEND care_expected_plants --expect-plant ${plant})
endforeach()
add_test(NAME care_vs_scipy
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_care_against_scipy.py
          --dump $<TARGET_FILE:care_dump> --plugin-dir ${TUNER_PLUGIN_OUTPUT_DIR}
          ${care_expected_plants})
