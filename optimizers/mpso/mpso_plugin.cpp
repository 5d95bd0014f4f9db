// The plugin entry point of MPSO.
#include "mpso.hpp"
#include "tuner/plugin.hpp"

TUNER_PLUGIN(tuner::PluginKind::optimizer, "mpso", "1.0.0",
             "modified particle swarm of Karam & Mjeed 2018 (Eqs. 40-45)",
             tuner::optimizers::MpsoFactory)
