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
  ${plugins}/lqr/lqr.cpp
  ${plugins}/state_feedback/state_feedback.cpp)
target_include_directories(plant_tests PRIVATE
  ${plugins}/twsb ${plugins}/lqr ${plugins}/state_feedback)
target_link_libraries(plant_tests PRIVATE Eigen3::Eigen twsb_model)

# Physics of the other bundled plants' equations (docs/plant.md), from their model headers.
tuner_add_gtest(plant_models_tests
  cartpole_physics_test.cpp
  dc_motor_physics_test.cpp
  double_cartpole_physics_test.cpp
  maglev_physics_test.cpp)
target_include_directories(plant_models_tests PRIVATE
  ${plugins}/cartpole ${plugins}/dc_motor ${plugins}/double_cartpole ${plugins}/maglev)
target_link_libraries(plant_models_tests PRIVATE Eigen3::Eigen)

# The plugins' plants themselves.
tuner_add_gtest(bundled_plants_tests bundled_plants_test.cpp
  ${plugins}/cartpole/cartpole.cpp
  ${plugins}/dc_motor/dc_motor.cpp
  ${plugins}/double_cartpole/double_cartpole.cpp
  ${plugins}/maglev/maglev.cpp)
target_include_directories(bundled_plants_tests PRIVATE ${plugins}/shared
  ${plugins}/cartpole ${plugins}/dc_motor ${plugins}/double_cartpole ${plugins}/maglev)
