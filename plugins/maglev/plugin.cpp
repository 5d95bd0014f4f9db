// The plugin entry point of the maglev plant; the plant itself is in maglev.hpp/.cpp.
#include "tuner/plugin.hpp"

#include "maglev.hpp"

TUNER_PLUGIN(tuner::PluginKind::plant, "maglev", "1.0.0",
             "a ball levitated below an electromagnet: gap, its rate and coil current (3 states)",
             tuner::maglev::MaglevFactory)
