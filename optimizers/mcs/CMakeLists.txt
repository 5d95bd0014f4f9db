tuner_add_plugin(mcs mcs.cpp mcs_plugin.cpp)
