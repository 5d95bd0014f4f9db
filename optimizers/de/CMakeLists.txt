tuner_add_plugin(de de.cpp de_plugin.cpp)
target_link_libraries(de PRIVATE tuner::swarm)
