# Faults inside plugins through a real tuner run, with a controller that misbehaves on purpose.
tuner_test_plugin(faulty plugins faulty_controller.cpp)
tuner_add_gtest(fault_tests plugin_fault_test.cpp)
target_link_libraries(fault_tests PRIVATE nlohmann_json::nlohmann_json)
target_compile_definitions(fault_tests PRIVATE
  FAULTY_PLUGIN_FOLDER="${CMAKE_CURRENT_BINARY_DIR}/plugins")
add_dependencies(fault_tests tuner faulty rogue-plant rogue-controller rogue-optimizer)
# One plugin of each kind that misbehaves where TUNER_TEST_FAULT says (rogue_fault.hpp), for the
# plugin-boundary rows of the error table (docs/errors.md) and the tests below.
tuner_test_plugin(rogue-plant plugins rogue_plant.cpp)
tuner_test_plugin(rogue-controller plugins rogue_controller.cpp)
tuner_test_plugin(rogue-optimizer plugins rogue_optimizer.cpp)
# The same rogue plant under another version (1.1.0), with the rogue controller beside it: a
# rank that loads plugins-v2 has another version of plant 'rogue' (tests/mpi, mode version).
tuner_test_plugin(rogue-plant-v2 plugins-v2 rogue_plant.cpp)
target_compile_definitions(rogue-plant-v2 PRIVATE ROGUE_PLANT_VERSION="1.1.0")
tuner_test_plugin(rogue-controller-v2 plugins-v2 rogue_controller.cpp)
