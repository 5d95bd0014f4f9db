tuner_add_plugin(cmaes cmaes.cpp cmaes_plugin.cpp)
target_link_libraries(cmaes PRIVATE Eigen3::Eigen)
target_link_libraries(cmaes PRIVATE tuner::swarm)
