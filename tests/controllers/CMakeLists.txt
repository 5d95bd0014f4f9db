# The ismc and mismc controllers and the shared sliding-mode law. The plugins' classes and the
# twsb plant are linked in directly (no dlopen): the tests drive them in a Plant::step loop.
tuner_add_gtest(controllers_test
  sliding_mode_test.cpp ismc_test.cpp mismc_test.cpp plugin_test.cpp check_plant_test.cpp
  ${PROJECT_SOURCE_DIR}/plugins/ismc/ismc.cpp)
target_include_directories(controllers_test PRIVATE
  ${PROJECT_SOURCE_DIR}/plugins/ismc
  ${PROJECT_SOURCE_DIR}/plugins/twsb)
target_link_libraries(controllers_test PRIVATE twsb_model mismc_law)
