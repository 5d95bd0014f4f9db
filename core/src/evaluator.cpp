#include "tuner/evaluator.hpp"

#include <algorithm>
#include <cmath>
#include <exception>
#include <stdexcept>

#include "episode_support.hpp"
#include "tuner/format.hpp"
#include "tuner/metric_table.hpp"

namespace tuner {

EpisodeResult evaluate_episode(const EvaluationProblem& problem, std::span<const double> gains,
                               const ScenarioCase& scenario_case, TrajectorySink* sink) {
  EpisodeResult result;
  try {
    const std::unique_ptr<Controller> controller = problem.controller->create(
        gains, detail::controller_setup(problem, scenario_case.scenario.dt));
    if (!controller) {
      result.status = EpisodeStatus::failed;
      result.message = "the controller factory returned no controller";
      return result;
    }
    result = run_episode(*scenario_case.plant, *controller, scenario_case.scenario, sink);
  } catch (const std::exception& e) {
    result.status = EpisodeStatus::failed;
    result.message = std::string("creating the controller: ") + e.what();
  } catch (...) {
    result.status = EpisodeStatus::failed;
    result.message = "creating the controller: an exception that is not a std::exception";
  }
  detail::fail_if_metrics_not_finite(result);
  return result;
}

const EvaluationProblem& Evaluator::problem() const {
  if (!prepared_)
    throw std::logic_error("the " + backend() + " evaluator was not prepared with a problem");
  return problem_;
}

void Evaluator::set_problem(EvaluationProblem problem) {
  problem_ = std::move(problem);
  prepared_ = true;
}

void combine_costs(const EvaluationProblem& problem, BatchResult& result,
                   std::span<const double> candidate_violation) {
  const std::size_t cases = problem.cases.size();
  const std::size_t candidates = cases == 0 ? 0 : result.episodes.size() / cases;
  result.costs.resize(candidates);
  result.steps = 0;
  double scenario_costs[64];
  std::vector<double> many;  // only for more than 64 scenarios
  for (std::size_t i = 0; i < candidates; ++i) {
    double* costs = scenario_costs;
    if (cases > 64) {
      many.resize(cases);
      costs = many.data();
    }
    CandidateStanding standing;
    for (std::size_t j = 0; j < cases; ++j) {
      const EpisodeResult& e = result.episodes[i * cases + j];
      const Scenario& scenario = problem.cases[j].scenario;
      costs[j] = problem.objective.episode_cost(e, scenario.duration);
      result.steps += e.steps;
      standing.failed = standing.failed || e.status == EpisodeStatus::failed;
      standing.fell =
          standing.fell || e.status == EpisodeStatus::fell || e.status == EpisodeStatus::non_finite;
      standing.violation += total_violation(problem.objective.constraints, e, scenario);
    }
    if (!candidate_violation.empty()) standing.violation += candidate_violation[i];
    standing.objective_cost = problem.objective.combine({costs, cases});
    const bool constrained = !problem.objective.constraints.empty() || !candidate_violation.empty();
    result.costs[i] = constrained ? constrained_cost(standing) : standing.objective_cost;
  }
}

namespace detail {

void fail_if_metrics_not_finite(EpisodeResult& result) {
  if (result.status != EpisodeStatus::completed) return;
  // Every metric the table names but the step metrics (settling time is +inf when a step response
  // never settles): a NaN or inf among them is a plugin's fault, not a cost.
  for (const MetricInfo& metric : metric_table())
    if (!metric.step_only() && !std::isfinite(result.metrics.*metric.value)) {
      result.status = EpisodeStatus::failed;
      result.message = "the episode's metrics are not finite";
      return;
    }
}

}  // namespace detail

}  // namespace tuner
