# Lanes against the scalar path: the bundled lane plant and controllers linked in directly (no
# dlopen), a test controller without lanes, the twsb kernels of each instruction set.
set(plugins ${PROJECT_SOURCE_DIR}/plugins)
tuner_add_gtest(lanes_tests
  lanes_test.cpp lane_kernels_test.cpp
  ${plugins}/ismc/ismc.cpp
  ${plugins}/lqr/lqr.cpp
  ${plugins}/state_feedback/state_feedback.cpp)
target_include_directories(lanes_tests PRIVATE
  ${plugins}/twsb ${plugins}/ismc ${plugins}/lqr ${plugins}/state_feedback ${plugins}/shared)
target_link_libraries(lanes_tests PRIVATE twsb_model mismc_law Eigen3::Eigen)
target_include_directories(lanes_tests SYSTEM PRIVATE ${xsimd_INCLUDE_DIRS})
