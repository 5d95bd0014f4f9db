tuner_add_plugin(state-feedback state_feedback.cpp plugin.cpp)
target_link_libraries(state-feedback PRIVATE Eigen3::Eigen)
target_link_libraries(state-feedback PRIVATE tuner::control)
