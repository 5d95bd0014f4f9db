// The plugin entry point of the mismc controller; the controller is in mismc.hpp/.cpp.
#include "tuner/plugin.hpp"

#include "mismc.hpp"

TUNER_PLUGIN(tuner::PluginKind::controller, "mismc", "1.0.0",
             "integral sliding mode with Adaline (LMS) switching terms (Karam & Mjeed 2018)",
             tuner::mismc::MismcFactory)
