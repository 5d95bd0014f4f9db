// The plugin entry point of the twsb plant; the plant itself is in twsb.hpp/.cpp.
#include "tuner/plugin.hpp"

#include "twsb.hpp"

TUNER_PLUGIN(tuner::PluginKind::plant, "twsb", "1.0.0",
             "two-wheeled self-balancing robot (Karam & Mjeed 2018), exact 2x2 solve",
             tuner::twsb::TwsbFactory)
