#pragma once
// The best candidate of a search simulated again: per scenario on the nominal plant for its
// metrics, constraints and time responses, over the verification horizon, its margins, on every
// --vary set; and the warnings about it.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "margins_report.hpp"
#include "tune_plan.hpp"
#include "tuner/tuning.hpp"
#include "verification.hpp"

namespace tuner::app {

struct BestRun {
  std::vector<double> gains;  // every controller parameter
  nlohmann::json metrics = nlohmann::json::object();
  nlohmann::json trajectories = nlohmann::json::object();
  std::vector<std::string> constraint_lines, broken;
  bool feasible = false;
  std::vector<std::string> peaks;       // per scenario: the watched state's peak, for the summary
  std::vector<EpisodeResult> episodes;  // per scenario
  Verification verification;            // the nominal plant's
  ResultStability stability;
  nlohmann::json variations =
      nlohmann::json::array();  // the report's `variations` (empty without --vary)
  bool verified = false;        // the verification holds on the nominal plant and on every set
  std::string fall_warning;  // also said on stderr: a run whose best gains fall is no clean success
};

// `searched` (the evaluator's problem) is the problem the search evaluated: the best candidate
// runs through the same free-gains expansion as in the search. Appends its warnings.
BestRun simulate_best(const TuneProblem& p, Evaluator& evaluator, const TuneRequest& s,
                      const TuningResult& result, std::vector<std::string>& warnings);

// The report's verification: the nominal plant's; with --vary, `holds` only when every set's
// holds too.
nlohmann::json report_verification_json(const BestRun& best, const PlantShape& shape);

}  // namespace tuner::app
