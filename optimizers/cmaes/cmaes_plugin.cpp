// The plugin entry point of CMA-ES.
#include "cmaes.hpp"
#include "tuner/plugin.hpp"

TUNER_PLUGIN(tuner::PluginKind::optimizer, "cmaes", "1.0.0",
             "CMA-ES (Hansen's 2016 tutorial) with IPOP (Auger & Hansen 2005) or BIPOP (Hansen "
             "2009) restarts",
             tuner::optimizers::CmaesFactory)
