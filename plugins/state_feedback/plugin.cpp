// The plugin entry point; the controller itself is in state_feedback.hpp/.cpp (tests link those).
#include "tuner/plugin.hpp"

#include "state_feedback.hpp"

TUNER_PLUGIN(tuner::PluginKind::controller, "state-feedback", "1.0.0",
             "full state feedback Va = -K (s - s_ref) with a given gain",
             tuner::state_feedback::StateFeedbackFactory)
