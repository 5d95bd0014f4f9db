// The plugin entry point of uniform random search.
#include "random_search.hpp"
#include "tuner/plugin.hpp"

TUNER_PLUGIN(tuner::PluginKind::optimizer, "random", "1.0.0",
             "uniform random search in the box: the baseline",
             tuner::optimizers::RandomSearchFactory)
