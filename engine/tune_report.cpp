#include "tune_report.hpp"

#include "margins_report.hpp"
#include "report.hpp"
#include "tuner/lanes.hpp"
#include "tuner/version.hpp"
#include "verification.hpp"

namespace tuner::app {

using nlohmann::json;

namespace {

// Scenario name -> every plant parameter as that scenario simulates it (the nominal plant's).
json plant_values_json(const Problem& problem) {
  json out = json::object();
  for (std::size_t j = 0; j < problem.evaluation.cases.size(); ++j)
    out[problem.evaluation.cases[j].scenario.name] =
        gains_json(problem.plant_factory->parameters(), problem.plant_values[j]);
  return out;
}

// The report's warm_start: whether the controller's defaults started the search (asked for and
// in the first batch), the start rows handed to the optimizer, how many its first batch held and
// which it left out.
json warm_start_json(const TuneRequest& s, const SearchSetup& plan, const StartOutcome& start) {
  const bool defaults_left_out = plan.defaults_start && !start.missing.empty() &&
                                 start.missing.front() == plan.start_rows.front().where;
  return {{"defaults", s.warm_start && !defaults_left_out},
          {"rows", plan.start_rows.size()},
          {"in_first_batch", plan.start_rows.size() - start.missing.size()},
          {"left_out", start.missing}};
}

}  // namespace

json history_entry_json(const HistoryEntry& h) {
  return {{"iteration", h.iteration}, {"evaluations", h.evaluations},
          {"best_cost", h.best_cost}, {"iteration_best_cost", h.iteration_best},
          {"mean_cost", h.mean_cost}, {"fallen", h.fallen},
          {"wall_s", h.wall_s}};
}

json report_json(const TunePlan& plan, const TuneOutcome& outcome) {
  const TuneRequest& s = plan.request;
  const TuneProblem& p = plan.problem;
  const SearchRun& search = outcome.search;
  const BestRun& best = outcome.best;
  const RunPhases& phases = outcome.phases;
  const TuningResult& result = search.result;
  json history = json::array();
  for (const HistoryEntry& h : result.history) history.push_back(history_entry_json(h));
  const double wall = result.wall_s > 0.0 ? result.wall_s : 1e-9;
  return {
      {"schema_version", kReportSchemaVersion},
      {"tool_version", kToolVersion},
      {"command", "tune"},
      {"config", plan.identity.config},
      {"seed", s.seed},
      {"threads", search.threads},
      {"backend", search.backend},
      {"evaluator", search.evaluator},
      {"lanes", {{"used", search.lanes}, {"width", search.lanes ? lane_group_size() : 1}}},
      {"plugins", plan.identity.plugins},
      {"shape", shape_json(p.problem.shape)},
      {"parameters", parameters_json(p.controller_params)},
      {"scenarios", plan.identity.scenarios},
      {"plant_values", plant_values_json(p.nominal)},
      {"model_values", gains_json(p.problem.plant_factory->parameters(), p.problem.model_values)},
      {"history", history},
      {"result",
       {{"best",
         {{"cost", result.best_cost}, {"gains", gains_json(p.controller_params, best.gains)}}},
        {"feasible", best.feasible},
        {"metrics", best.metrics},
        {"trajectory", best.trajectories}}},
      {"verification", report_verification_json(best, p.problem.shape)},
      {"stability", stability_json(best.stability, s.margin_constraints)},
      {"variations", best.variations},
      {"warm_start", warm_start_json(s, plan.search, search.start)},
      {"warnings", outcome.warnings},
      {"status", to_string(result.status)},
      {"stop_reason", result.stop_reason},
      {"evaluations", result.evaluations},
      {"max_evaluations", s.max_evaluations ? json(*s.max_evaluations) : json(nullptr)},
      {"failed_episodes", result.failed_episodes},
      {"failures", result.failures},
      {"timing",
       {{"wall_s", result.wall_s},
        {"cpu_s", result.cpu_s},
        {"episodes", result.episodes},
        {"steps", result.steps},
        {"episodes_per_s", static_cast<double>(result.episodes) / wall},
        {"steps_per_s", static_cast<double>(result.steps) / wall},
        {"lane_steps", result.lane_steps},
        {"lane_efficiency", result.lane_steps == 0 ? json(nullptr)
                                                   : json(static_cast<double>(result.steps) /
                                                          static_cast<double>(result.lane_steps))},
        {"setup_s", phases.setup_s},
        {"evaluation_s", result.evaluation_s},
        {"best_s", phases.best_s}}},
  };
}

}  // namespace tuner::app
