tuner_add_plugin(lqr lqr.cpp plugin.cpp)
target_link_libraries(lqr PRIVATE Eigen3::Eigen)
target_link_libraries(lqr PRIVATE tuner::control)
