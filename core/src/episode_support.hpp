#pragma once
// What the scalar episode runner (episode.cpp) and the lane runner (lane_evaluation.cpp) share,
// so that a candidate's result means the same on both paths.
#include <cstddef>
#include <string>
#include <vector>

#include "tuner/controller.hpp"
#include "tuner/episode.hpp"
#include "tuner/evaluator.hpp"
#include "tuner/metrics.hpp"
#include "tuner/plant.hpp"
#include "tuner/reference_profile.hpp"
#include "tuner/scenario.hpp"

namespace tuner::detail {

// The accumulator of an episode of this scenario: step metrics for a step reference (its size
// from the tracked output's initial value), and the tail window (the last kTailFraction of its
// duration) with its settling band.
MetricsAccumulator make_accumulator(const Scenario& scenario, const PlantShape& shape);

// The index in bounds of the first terminal bound the state s (any indexable of doubles, a lane
// state's column through `at`) is outside of, or bounds.size(). Branch-free enough for the step
// loop: a plant without windows pays one size test.
template <class Get>
std::size_t outside_bound(const std::vector<TerminalBound>& bounds, const Get& at) {
  for (std::size_t b = 0; b < bounds.size(); ++b) {
    const double v = at(bounds[b].state);
    if (v <= bounds[b].lower || v >= bounds[b].upper) return b;
  }
  return bounds.size();
}

// Where the loop reads the state: the tracked output and the watched (terminal) state.
struct StateIndices {
  std::size_t tracked = 0;
  std::size_t watched = 0;
};
StateIndices state_indices(const PlantShape& shape);

// The message of an episode whose controller returned `commanded` (not finite) at t.
std::string non_finite_input_message(double commanded, double t);

// What a controller of `problem` is created with for a scenario of control period dt: the model
// plant and its shape (the scalar and the lane controllers alike).
inline ControllerSetup controller_setup(const EvaluationProblem& problem, double dt) {
  return {problem.model.get(), dt, problem.model ? &problem.model->shape() : nullptr};
}

// A completed episode whose metrics are not all finite becomes a failed one.
void fail_if_metrics_not_finite(EpisodeResult& result);

}  // namespace tuner::detail
