// The plugin entry point of standard PSO.
#include "pso.hpp"
#include "tuner/plugin.hpp"

TUNER_PLUGIN(tuner::PluginKind::optimizer, "pso", "1.0.0",
             "standard particle swarm: Shi-Eberhart inertia weight or Clerc-Kennedy constriction",
             tuner::optimizers::PsoFactory)
