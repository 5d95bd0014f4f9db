#pragma once
// The tune report (docs/report.md): the one document a tune run makes of its plan and outcome,
// whether written to a file, handed to Python or read by a campaign.
#include <nlohmann/json.hpp>

#include "tune_plan.hpp"
#include "tune_search.hpp"
#include "tuner/tuning.hpp"

namespace tuner::app {

// One iteration as the report's history holds it.
nlohmann::json history_entry_json(const HistoryEntry& h);

// The report of a run: its identity's config, scenarios and plugins, the problem, the search's
// history and result, the best candidate's metrics, time responses, verification, margins and
// plant sets, the warnings and the timing.
nlohmann::json report_json(const TunePlan& plan, const TuneOutcome& outcome);

}  // namespace tuner::app
