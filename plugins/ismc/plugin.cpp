// The plugin entry point of the ismc controller; the controller is in ismc.hpp/.cpp.
#include "tuner/plugin.hpp"

#include "ismc.hpp"

TUNER_PLUGIN(tuner::PluginKind::controller, "ismc", "1.0.0",
             "integral sliding mode, summed x and theta loops (Karam & Mjeed 2018, signs fixed)",
             tuner::ismc::IsmcFactory)
