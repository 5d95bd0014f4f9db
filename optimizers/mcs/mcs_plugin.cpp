// The plugin entry point of MCS.
#include "mcs.hpp"
#include "tuner/plugin.hpp"

TUNER_PLUGIN(tuner::PluginKind::optimizer, "mcs", "1.0.0",
             "modified cuckoo search of Karam & Mjeed 2018 (Eqs. 46-49)",
             tuner::optimizers::McsFactory)
