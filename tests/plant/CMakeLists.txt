# Physics of the twsb plant, the linear-algebra helpers and the baseline controllers. The plugins'
# classes are linked in directly (their entry points stay in the plugins' plugin.cpp).
set(plugins ${PROJECT_SOURCE_DIR}/plugins)
tuner_add_gtest(plant_tests
  plant_physics_test.cpp
  plant_inputs_test.cpp
  plant_overrides_test.cpp
  linear_model_test.cpp
  controllers_test.cpp
  any_plant_lqr_test.cpp
  ${plugins}/twsb/twsb.cpp
  ${plugins}/lqr/lqr.cpp
  ${plugins}/state_feedback/state_feedback.cpp)
target_include_directories(plant_tests PRIVATE
  ${plugins}/twsb ${plugins}/lqr ${plugins}/state_feedback)
target_link_libraries(plant_tests PRIVATE Eigen3::Eigen)
