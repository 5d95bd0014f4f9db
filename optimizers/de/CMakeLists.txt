tuner_add_plugin(de de.cpp de_plugin.cpp)
