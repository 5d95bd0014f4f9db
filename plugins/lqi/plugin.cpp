// The plugin entry point; the controller itself is in lqi.hpp/.cpp.
#include "tuner/plugin.hpp"

#include "lqi.hpp"

TUNER_PLUGIN(tuner::PluginKind::controller, "lqi", "1.0.0",
             "LQR with integral action on the tracking error, feedforward of the model's steady "
             "state",
             tuner::lqi::LqiFactory)
