tuner_add_plugin(mcs mcs.cpp mcs_plugin.cpp)
target_link_libraries(mcs PRIVATE tuner::swarm)
