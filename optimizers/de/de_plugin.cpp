// The plugin entry point of differential evolution.
#include "de.hpp"
#include "tuner/plugin.hpp"

TUNER_PLUGIN(tuner::PluginKind::optimizer, "de", "1.0.0",
             "differential evolution: DE/rand/1/bin (Storn-Price 1997) or self-adaptive jDE "
             "(Brest et al. 2006)",
             tuner::optimizers::DeFactory)
