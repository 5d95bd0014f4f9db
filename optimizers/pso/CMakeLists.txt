tuner_add_plugin(pso pso.cpp pso_plugin.cpp)
