tuner_add_plugin(cs cs.cpp cs_plugin.cpp)
target_link_libraries(cs PRIVATE tuner::swarm)
