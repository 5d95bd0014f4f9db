tuner_add_plugin(cs cs.cpp cs_plugin.cpp)
