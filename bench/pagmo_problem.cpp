#include "pagmo_problem.hpp"

#include <vector>

namespace tuner::bench {

pagmo::vector_double PagmoEpisodeProblem::fitness(const pagmo::vector_double& gains) const {
  // The candidate's episodes reduced by the evaluator's own combine_costs: with constraints, the
  // same feasibility-first cost bands (constraint.hpp) that our optimizers are told.
  BatchResult result;
  result.episodes.reserve(problem_->cases.size());
  for (const ScenarioCase& c : problem_->cases)
    result.episodes.push_back(evaluate_episode(*problem_, gains, c));
  combine_costs(*problem_, result);
  steps_->fetch_add(result.steps, std::memory_order_relaxed);
  return {result.costs.front()};
}

}  // namespace tuner::bench
