#pragma once
// Evaluating a batch of candidates: one episode per (candidate, scenario) pair.
//
// The evaluator is a backend behind an interface: oneTBB on one machine now, a distributed
// backend later, taking the same batches without the optimizers knowing. Every backend must give
// results that depend only on the inputs: each task writes its own preallocated slot, and the
// per-candidate costs are combined serially afterwards.
#include <cstddef>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "tuner/controller.hpp"
#include "tuner/episode.hpp"
#include "tuner/export.hpp"
#include "tuner/lanes.hpp"
#include "tuner/objective.hpp"
#include "tuner/optimizer.hpp"
#include "tuner/plant.hpp"
#include "tuner/scenario.hpp"

namespace tuner {

struct ScenarioCase {
  Scenario scenario;
  std::shared_ptr<const Plant> plant;  // the plant under this scenario's conditions
};

// Everything an episode needs besides the gains; shared read-only by all tasks.
struct EvaluationProblem {
  std::shared_ptr<const ControllerFactory> controller;
  std::shared_ptr<const Plant> model;  // the controller's model of the plant
  std::vector<ScenarioCase> cases;
  Objective objective;
  // Evaluate lane groups on the lane interface (tuner/lanes.hpp) wherever the plant and the
  // controller offer it (lanes_available()); false: one candidate at a time everywhere.
  bool lanes = false;
};

struct BatchResult {
  std::vector<EpisodeResult> episodes;  // candidate-major: episodes[i * cases + j]
  std::vector<double> costs;            // one per candidate
  std::size_t steps = 0;                // integration steps over the batch
};

// One episode of one candidate in one scenario; exceptions become a failed result.
TUNER_CORE_EXPORT EpisodeResult evaluate_episode(const EvaluationProblem& problem,
                                                 std::span<const double> gains,
                                                 const ScenarioCase& scenario_case,
                                                 TrajectorySink* sink = nullptr);

// Whether every scenario's plant and the controller (for the problem's model) offer lanes: what
// `lanes = true` makes the backends use.
TUNER_CORE_EXPORT bool lanes_available(const EvaluationProblem& problem);

// The episodes of candidates [begin, end) of `candidates` in scenario case `scenario`, written to
// out[(i - begin) * cases + scenario]: one lane group (begin a multiple of lane_group_size(),
// end - begin at most it) on the lane interface when problem.lanes and both plugins offer it,
// else one evaluate_episode per candidate. A lane group whose plugins throw is evaluated again
// one candidate at a time, whose results it keeps. Runs on the calling thread. True if the
// results came from the lane interface.
TUNER_CORE_EXPORT bool evaluate_lane_group(const EvaluationProblem& problem,
                                           const Batch& candidates, std::size_t begin,
                                           std::size_t end, std::size_t scenario,
                                           std::span<EpisodeResult> out);

// The serial reduction shared by every backend: per-candidate costs from the episodes.
TUNER_CORE_EXPORT void combine_costs(const EvaluationProblem& problem, BatchResult& result);

class TUNER_CORE_EXPORT Evaluator {
 public:
  virtual ~Evaluator();
  virtual void evaluate_batch(const EvaluationProblem& problem, const Batch& candidates,
                              BatchResult& result) = 0;
  virtual std::string backend() const = 0;
  virtual int threads() const = 0;
};

// oneTBB backend on a task arena of `threads` threads (0: all cores; at most all cores, and
// threads() says how many it uses).
TUNER_CORE_EXPORT std::unique_ptr<Evaluator> make_tbb_evaluator(int threads);

}  // namespace tuner
