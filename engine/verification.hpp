#pragma once
// The verification of a result (docs/report.md, "verification"): its gains simulated again over
// a horizon longer than the episode the search saw. A fixed-length ISE rewards gains that fail
// just after the episode ends; this says whether they complete, settle and stay settled, and
// keep every constraint, when the plant runs on.
#include <nlohmann/json.hpp>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "request_values.hpp"
#include "tuner/constraint.hpp"
#include "tuner/episode.hpp"
#include "tuner/evaluator.hpp"

namespace tuner::app {

// The default horizon, in episodes of each scenario.
inline constexpr double kVerifyEpisodes = 3.0;

// --verify-horizon as given: seconds for every scenario, 0 to skip, or (nullopt) three times
// each scenario's duration; --require-verified.
struct VerifyOptions {
  std::optional<double> horizon_s;
  bool required = false;
};

// Reads --verify-horizon and --require-verified; UsageError for a horizon that is not 0 or a
// positive number of seconds.
VerifyOptions verify_options(const RequestValues& request);

// Refuses (UsageError), before any search, a horizon the scenarios cannot run: too many steps at
// their dt.
void check_verify_horizon(const VerifyOptions& options, std::span<const Scenario> scenarios);

// What one episode says: a tune's verification of each scenario and `tuner simulate` both judge
// by it. It holds when the episode completes, settles (metric `settled`: |e| within the settling
// band over its last 20 %) and keeps every constraint that applies.
struct Verdict {
  bool completed = false;
  bool settled = false;
  nlohmann::json constraints = nlohmann::json::array();  // constraints_json over the episode
  bool holds = false;
  std::string failure;  // what failed and when; empty when it holds
};

Verdict judge_episode(const EpisodeResult& episode, const Scenario& scenario,
                      std::span<const Constraint> constraints, const PlantShape& shape);

// The verdict's fields for a report: holds, completed, settled, tail_start, settling_band,
// constraints and, when it does not hold, failure.
nlohmann::json verdict_json(const Verdict& verdict, const Scenario& scenario,
                            const PlantShape& shape);

// Each scenario of the searched problem again with the best gains over the horizon.
struct Verification {
  bool skipped = true;  // --verify-horizon 0
  std::optional<double> horizon_s;
  std::vector<Scenario> scenarios;  // the searched ones, with the horizon as their duration
  std::vector<EpisodeResult> episodes;
  std::vector<Verdict> verdicts;
  bool holds() const;  // every scenario's verdict holds (false when skipped)
};

// `free_gains` as the search saw them (expanded by the problem's free-gains map).
Verification verify_result(const EvaluationProblem& searched, std::span<const double> free_gains,
                           const PlantShape& shape, const VerifyOptions& options);

// verify_result in two steps, so that its episodes can run beside other work:
// start_verification sets the scenarios with the horizon as their duration (none when skipped)
// and sizes the results; verify_scenario runs and judges scenario j, writing only entry j.
Verification start_verification(const EvaluationProblem& searched, const VerifyOptions& options);
void verify_scenario(Verification& verification, const EvaluationProblem& searched,
                     std::span<const double> free_gains, std::size_t j, const PlantShape& shape);

// The report's `verification` object.
nlohmann::json verification_json(const Verification& verification, const PlantShape& shape);

// The summary's one line, without indent: "verification over 30 s (3 episodes): holds in every
// scenario (completed, settled, every constraint kept)", or "... does NOT hold in scenario 'step'
// (warnings below)".
std::string verification_line(const Verification& verification);

// One warning per scenario that does not hold, among the run's warnings (the report's and the
// summary's, on stdout like the others; --require-verified makes it an error): "verification
// over 30 s: scenario 'step': the plant fell at t = 10.6 s".
std::vector<std::string> verification_warnings(const Verification& verification);

}  // namespace tuner::app
