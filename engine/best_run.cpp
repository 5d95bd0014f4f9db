#include "best_run.hpp"

#include <functional>
#include <sstream>

#include "margin_constraints.hpp"
#include "plant_variations.hpp"
#include "report.hpp"
#include "run_warnings.hpp"
#include "tuner/format.hpp"

namespace tuner::app {

using nlohmann::json;

namespace {

// One line naming every scenario the best gains do not complete: where they fall, and when, or
// why they fail. Empty when they complete every scenario.
std::string best_gains_warning(const std::vector<ScenarioCase>& cases,
                               const std::vector<EpisodeResult>& best_episodes,
                               const PlantShape& shape) {
  std::string line;
  for (std::size_t j = 0; j < cases.size(); ++j) {
    const std::string& scenario = cases[j].scenario.name;
    const EpisodeResult& e = best_episodes[j];
    if (e.status == EpisodeStatus::completed) continue;
    line += line.empty() ? "with the best gains " : "; ";
    if (e.status == EpisodeStatus::fell || e.status == EpisodeStatus::non_finite) {
      std::ostringstream time;  // 6 digits, as the summary prints times
      time << e.end_time;
      line += end_phrase(e, shape) + " in scenario '" + scenario + "' at t = " + time.str() + " s";
    } else
      line += "the episode failed in scenario '" + scenario + "': " + e.message;
  }
  return line;
}

// One plant set of --vary: every scenario again with the best gains on it.
struct SetRun {
  json metrics = json::object();  // per scenario, as result.metrics
  bool feasible = true;           // every scenario completes and keeps every constraint
  std::string fall_warning;
  Verification verification;
};

// "M=3.2, R=2.1": a set's values, for warnings.
std::string set_text(const std::vector<Setting>& set) {
  std::string text;
  for (const Setting& v : set)
    text += (text.empty() ? "" : ", ") + v.key + "=" + short_number(v.value);
  return text;
}

// Set k's cases of the searched problem (scenario-major: ProblemSpec::variations).
SetRun simulate_set(const EvaluationProblem& searched, const TuneProblem& p, std::size_t k,
                    std::span<const double> free_gains, const VerifyOptions& verify) {
  SetRun run;
  EvaluationProblem set_problem = searched;
  set_problem.cases.clear();
  for (std::size_t j = k; j < searched.cases.size(); j += p.variations.size())
    set_problem.cases.push_back(searched.cases[j]);
  const std::vector<Constraint>& constraints = searched.objective.constraints;
  std::vector<EpisodeResult> episodes;
  for (const ScenarioCase& c : set_problem.cases) {
    const EpisodeResult e = evaluate_episode(set_problem, free_gains, c);
    json m = episode_json(e, p.problem.shape);
    if (!constraints.empty()) {
      m["constraints"] = constraints_json(constraints, e, c.scenario);
      for (const json& held : m["constraints"])
        run.feasible = run.feasible && held["holds"].get<bool>();
    }
    run.feasible = run.feasible && e.status == EpisodeStatus::completed;
    run.metrics[c.scenario.name] = std::move(m);
    episodes.push_back(e);
  }
  run.fall_warning = best_gains_warning(set_problem.cases, episodes, p.problem.shape);
  run.verification = verify_result(set_problem, free_gains, p.problem.shape, verify);
  return run;
}

}  // namespace

// `searched` is the problem the search evaluated: the best candidate runs through the same
// free-gains expansion as in the search, on the nominal plant and on every --vary set.
// The best candidate's episodes, verification, margins and --vary sets are independent: they run
// as jobs on the evaluator's threads (Evaluator::run_jobs), each writing its own slot, and are
// put together below in a fixed order, so the report is the same at any thread count.
BestRun simulate_best(const TuneProblem& p, Evaluator& evaluator, const TuneRequest& s,
                      const TuningResult& result, std::vector<std::string>& warnings) {
  const EvaluationProblem& searched = evaluator.problem();
  BestRun best;
  best.gains = p.layout.expand(result.best_gains);
  const std::vector<Constraint>& constraints = searched.objective.constraints;
  const std::vector<ScenarioCase>& nominal = p.nominal.evaluation.cases;
  EvaluationProblem nominal_problem = searched;
  nominal_problem.cases = nominal;
  std::vector<EpisodeResult> episodes(nominal.size());
  std::vector<json> trajectories(nominal.size());
  std::vector<SetRun> set_runs(p.variations.size());
  best.verification = start_verification(nominal_problem, s.verify);
  std::vector<std::function<void()>> jobs;
  for (std::size_t j = 0; j < nominal.size(); ++j)
    jobs.emplace_back([&, j] {
      const ScenarioCase& c = nominal[j];
      TrajectoryRecorder recorder(p.problem.shape,
                                  s.trajectory_points == 0
                                      ? 1
                                      : decimation_stride(c.scenario.steps(), s.trajectory_points));
      episodes[j] = evaluate_episode(searched, result.best_gains, c, &recorder);
      recorder.finish();
      trajectories[j] = recorder.to_json();
    });
  for (std::size_t j = 0; j < best.verification.scenarios.size(); ++j)
    jobs.emplace_back([&, j] {
      verify_scenario(best.verification, nominal_problem, result.best_gains, j, p.problem.shape);
    });
  jobs.emplace_back([&] { best.stability = result_stability(searched, result.best_gains); });
  // Margin constraints add to the search's cost outside the episodes: no comparison then.
  std::string lanes_disagree;
  if (s.margin_constraints.empty())
    jobs.emplace_back([&] {
      lanes_disagree = lane_agreement_warning(searched, result.best_gains, result.best_cost);
    });
  for (std::size_t k = 0; k < p.variations.size(); ++k)
    jobs.emplace_back(
        [&, k] { set_runs[k] = simulate_set(searched, p, k, result.best_gains, s.verify); });
  evaluator.run_jobs(jobs);

  bool any_fell = false;
  for (std::size_t j = 0; j < nominal.size(); ++j) {
    const ScenarioCase& c = nominal[j];
    const EpisodeResult& e = episodes[j];
    any_fell = any_fell || e.status != EpisodeStatus::completed;
    best.metrics[c.scenario.name] = episode_json(e, p.problem.shape);
    best.peaks.push_back(watched_peak(e.metrics, p.problem.shape));
    if (!constraints.empty())
      best.metrics[c.scenario.name]["constraints"] = constraints_json(constraints, e, c.scenario);
    best.trajectories[c.scenario.name] = std::move(trajectories[j]);
  }
  // Feasible: upright everywhere and every constraint holds (the same test the cost bands use).
  for (std::size_t j = 0; j < nominal.size(); ++j)
    for (const json& k :
         best.metrics[nominal[j].scenario.name].value("constraints", json::array())) {
      const std::string line =
          constraint_line(k, nominal[j].scenario.name, episodes[j], p.problem.shape);
      best.constraint_lines.push_back(line);
      if (!k["holds"].get<bool>()) best.broken.push_back(line);
    }
  best.fall_warning = best_gains_warning(nominal, episodes, p.problem.shape);
  if (!best.fall_warning.empty()) warnings.push_back(best.fall_warning);
  if (!lanes_disagree.empty()) warnings.push_back(lanes_disagree);
  for (const Constraint& k : s.margin_constraints) {
    const ConstraintCheck check = check_margin_constraint(k, best.stability.margins);
    const std::string line = margin_constraint_line(k, check);
    best.constraint_lines.push_back(line);
    if (!check.holds) best.broken.push_back(line);
  }
  // Feasible on the nominal plant (the sets are judged below): upright, every constraint kept.
  best.feasible = !any_fell && best.broken.empty();
  for (std::string& w : verification_warnings(best.verification)) warnings.push_back(std::move(w));
  best.verified = best.verification.holds();
  std::vector<json> set_results;
  for (std::size_t k = 0; k < p.variations.size(); ++k) {
    const SetRun& run = set_runs[k];
    best.feasible = best.feasible && run.feasible;
    best.verified = best.verified && run.verification.holds();
    const std::string prefix =
        "plant set " + std::to_string(k) + " (" + set_text(p.variations[k]) + "): ";
    if (!run.fall_warning.empty()) warnings.push_back(prefix + run.fall_warning);
    for (std::string& w : verification_warnings(run.verification)) warnings.push_back(prefix + w);
    set_results.push_back({{"metrics", run.metrics},
                           {"feasible", run.feasible},
                           {"verification", verification_json(run.verification, p.problem.shape)}});
  }
  if (!p.variations.empty()) best.variations = variations_json(p.variations, set_results);
  for (std::string& w : edge_warnings(p.layout, result.best_gains))
    warnings.push_back(std::move(w));
  for (std::string& w : near_fall_warnings(p.scenarios, episodes, p.problem.shape))
    warnings.push_back(std::move(w));
  best.episodes = std::move(episodes);
  return best;
}

json report_verification_json(const BestRun& best, const PlantShape& shape) {
  json v = verification_json(best.verification, shape);
  if (!best.variations.empty()) {
    v["nominal_holds"] = v["holds"];
    v["holds"] = best.verified;
  }
  return v;
}

}  // namespace tuner::app
