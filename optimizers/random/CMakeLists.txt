tuner_add_plugin(random random_search.cpp random_plugin.cpp)
target_link_libraries(random PRIVATE tuner::swarm)
