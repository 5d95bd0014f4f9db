#pragma once
// A pagmo2 user-defined problem whose fitness is the engine's own cost of a candidate: one episode
// per scenario through evaluate_episode and the problem's Objective, exactly what the oneTBB
// evaluator computes for our optimizers. Copies share the read-only EvaluationProblem, so pagmo's
// thread_bfe can evaluate copies in parallel, and an atomic count of integration steps, so a run's
// wall time per step can be compared with ours.
#include <atomic>
#include <cstddef>
#include <memory>
#include <pagmo/types.hpp>
#include <string>
#include <utility>

#include "tuner/evaluator.hpp"
#include "tuner/optimizer.hpp"

namespace tuner::bench {

class PagmoEpisodeProblem {
 public:
  PagmoEpisodeProblem() = default;  // pagmo requires a default constructor
  PagmoEpisodeProblem(std::shared_ptr<const EvaluationProblem> problem, Box box,
                      std::shared_ptr<std::atomic<std::size_t>> steps)
      : problem_(std::move(problem)), box_(std::move(box)), steps_(std::move(steps)) {}

  pagmo::vector_double fitness(const pagmo::vector_double& gains) const;
  std::pair<pagmo::vector_double, pagmo::vector_double> get_bounds() const {
    return {box_.lower, box_.upper};
  }
  std::string get_name() const { return "tuner episode cost"; }

 private:
  std::shared_ptr<const EvaluationProblem> problem_;
  Box box_;
  std::shared_ptr<std::atomic<std::size_t>> steps_;
};

}  // namespace tuner::bench
