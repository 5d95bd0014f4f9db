// The plugin entry point of the double-cartpole plant; the plant itself is in
// double_cartpole.hpp/.cpp.
#include "tuner/plugin.hpp"

#include "double_cartpole.hpp"

TUNER_PLUGIN(tuner::PluginKind::plant, "double-cartpole", "1.0.0",
             "a double inverted pendulum on a force-driven cart, Bogdanov 2004 (6 states)",
             tuner::double_cartpole::DoubleCartpoleFactory)
