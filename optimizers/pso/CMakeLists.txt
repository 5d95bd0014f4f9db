tuner_add_plugin(pso pso.cpp pso_plugin.cpp)
target_link_libraries(pso PRIVATE tuner::swarm)
