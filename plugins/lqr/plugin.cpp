// The plugin entry point; the controller itself is in lqr.hpp/.cpp (tests link those).
#include "tuner/plugin.hpp"

#include "lqr.hpp"

TUNER_PLUGIN(tuner::PluginKind::controller, "lqr", "1.0.0",
             "LQR state feedback: K from the model's upright linearization and the CARE",
             tuner::lqr::LqrFactory)
