# Bad input is tested from the table in docs/errors.md (tests/errors), not here.
tuner_add_gtest(cli_tests cli_test.cpp resume_test.cpp constraint_warm_start_test.cpp rerun_test.cpp
                report_reader_test.cpp)
target_link_libraries(cli_tests PRIVATE nlohmann_json::nlohmann_json)
add_dependencies(cli_tests tuner)
# The rogue test plugins (tests/faults), which work as a plant, controller and optimizer when no
# fault is asked for: quick runs, and plugins that live only in a folder a test names.
target_compile_definitions(cli_tests PRIVATE
  ROGUE_PLUGIN_FOLDER="${PROJECT_BINARY_DIR}/tests/faults/plugins")
add_dependencies(cli_tests rogue-plant rogue-controller rogue-optimizer)

# Output files safe in a shared folder, and plugin permission warnings (issue 18).
tuner_add_gtest(output_file_tests output_files_test.cpp)
target_link_libraries(output_file_tests PRIVATE nlohmann_json::nlohmann_json)
add_dependencies(output_file_tests tuner)

# Command-line conventions (issue 17, point 1).
tuner_add_gtest(cli_convention_tests conventions_test.cpp)
target_link_libraries(cli_convention_tests PRIVATE nlohmann_json::nlohmann_json)
add_dependencies(cli_convention_tests tuner)

# tuner simulate --from-report and the plant values in the report and summary (issue 17, point 2).
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME cli_from_report
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/from_report_test.py -v
          --tuner $<TARGET_FILE:tuner> --work-dir ${CMAKE_CURRENT_BINARY_DIR}/from_report_test)
set_tests_properties(cli_from_report PROPERTIES TIMEOUT 300)
# Zero-offset tracking on maglev and dc-motor: feedforward (lqr, state-feedback) and lqi (issue 25).
add_test(NAME cli_zero_offset
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/zero_offset_test.py -v
          --tuner $<TARGET_FILE:tuner> --work-dir ${CMAKE_CURRENT_BINARY_DIR}/zero_offset_test)
set_tests_properties(cli_zero_offset PROPERTIES TIMEOUT 600)
# A non-finite state is its own outcome in the report, the summary and simulate (issues 25, 30).
add_test(NAME cli_non_finite
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/non_finite_test.py -v
          --tuner $<TARGET_FILE:tuner> --plugin-dir ${PROJECT_BINARY_DIR}/tests/faults/plugins
          --work-dir ${CMAKE_CURRENT_BINARY_DIR}/non_finite_test)
# The bundled plants of issue 14 in `tuner plugins --json`.
tuner_add_gtest(bundled_plants_listing_tests bundled_plants_listing_test.cpp)
target_link_libraries(bundled_plants_listing_tests PRIVATE nlohmann_json::nlohmann_json)
add_dependencies(bundled_plants_listing_tests tuner)
# The verification of a result, its tail metrics and input figures (issue 24).
add_test(NAME cli_verification
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/verification_test.py -v
          --tuner $<TARGET_FILE:tuner> --work-dir ${CMAKE_CURRENT_BINARY_DIR}/verification_test)
set_tests_properties(cli_verification PROPERTIES TIMEOUT 300)

# Plant uncertainty: --vary's sets, each against tuner simulate (issue 24 point 4).
add_test(NAME cli_plant_variations
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/plant_variations_test.py -v
          --tuner $<TARGET_FILE:tuner> --work-dir ${CMAKE_CURRENT_BINARY_DIR}/plant_variations_test)
set_tests_properties(cli_plant_variations PROPERTIES TIMEOUT 600)
if(TUNER_MPI_BUILT)
  set_property(TEST cli_plant_variations PROPERTY ENVIRONMENT
               "TUNER_TEST_MPIRUN=${MPIEXEC_EXECUTABLE}")
endif()

# Every key a config file accepts is honoured or refused, never ignored (issue 27).
add_test(NAME cli_config_keys
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/config_keys_test.py -v
          --tuner $<TARGET_FILE:tuner> --plugins ${PROJECT_BINARY_DIR}/tests/faults/plugins)
set_tests_properties(cli_config_keys PROPERTIES TIMEOUT 300)
