// The plugin entry point of the cartpole plant; the plant itself is in cartpole.hpp/.cpp.
#include "tuner/plugin.hpp"

#include "cartpole.hpp"

TUNER_PLUGIN(tuner::PluginKind::plant, "cartpole", "1.0.0",
             "a pole on a cart driven by a DC motor through a pulley (4 states)",
             tuner::cartpole::CartpoleFactory)
