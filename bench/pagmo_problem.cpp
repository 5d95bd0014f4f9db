#include "pagmo_problem.hpp"

#include <vector>

namespace tuner::bench {

pagmo::vector_double PagmoEpisodeProblem::fitness(const pagmo::vector_double& gains) const {
  std::vector<double> scenario_costs;
  scenario_costs.reserve(problem_->cases.size());
  std::size_t steps = 0;
  for (const ScenarioCase& c : problem_->cases) {
    const EpisodeResult e = evaluate_episode(*problem_, gains, c);
    steps += e.steps;
    scenario_costs.push_back(problem_->objective.episode_cost(e, c.scenario.duration));
  }
  steps_->fetch_add(steps, std::memory_order_relaxed);
  return {problem_->objective.combine(scenario_costs)};
}

}  // namespace tuner::bench
