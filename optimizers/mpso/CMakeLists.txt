tuner_add_plugin(mpso mpso.cpp mpso_plugin.cpp)
target_link_libraries(mpso PRIVATE tuner::swarm)
