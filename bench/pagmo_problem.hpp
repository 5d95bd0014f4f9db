#pragma once
// A pagmo2 user-defined problem whose fitness is the engine's own cost of a candidate: one episode
// per scenario through evaluate_episode and the problem's Objective, exactly what the oneTBB
// evaluator computes for our optimizers. Copies share the read-only EvaluationProblem, so pagmo's
// thread_bfe can evaluate copies in parallel.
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
  PagmoEpisodeProblem(std::shared_ptr<const EvaluationProblem> problem, Box box)
      : problem_(std::move(problem)), box_(std::move(box)) {}

  pagmo::vector_double fitness(const pagmo::vector_double& gains) const;
  std::pair<pagmo::vector_double, pagmo::vector_double> get_bounds() const {
    return {box_.lower, box_.upper};
  }
  std::string get_name() const { return "tuner episode cost"; }

 private:
  std::shared_ptr<const EvaluationProblem> problem_;
  Box box_;
};

}  // namespace tuner::bench
