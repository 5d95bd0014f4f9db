// The plugin entry point of standard cuckoo search.
#include "cs.hpp"
#include "tuner/plugin.hpp"

TUNER_PLUGIN(tuner::PluginKind::optimizer, "cs", "1.0.0",
             "standard cuckoo search of Yang & Deb 2009 (Levy flights by Mantegna's algorithm)",
             tuner::optimizers::CsFactory)
