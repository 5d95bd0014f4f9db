#pragma once
// Evaluating a batch of candidates: one episode per (candidate, scenario) pair.
//
// The evaluator is a backend behind an interface: oneTBB on one machine, or several processes,
// taking the same batches without the optimizers knowing. It is prepared once per run with the
// problem (a ProblemDescription any process can build it from), and a batch then carries only
// candidates. Every backend must give results that depend only on the inputs: each candidate's
// episodes go to their own preallocated slots (evaluate_slice), and the per-candidate costs are
// combined serially afterwards (combine_costs).
#include <cstddef>
#include <functional>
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
  // How a lane kernel's fault names the plugins (plugin_label, registry.hpp).
  std::string plant_plugin = "the plant";
  std::string controller_plugin = "the controller";
};

struct BatchResult {
  std::vector<EpisodeResult> episodes;  // candidate-major: episodes[i * cases + j]
  std::vector<double> costs;            // one per candidate
  std::size_t steps = 0;                // integration steps over the batch
  // What the steps cost on lanes: kLaneWidth for every step of the plant's lanes, idle lanes
  // included (a lane idles once the queue has no candidate left to start in it). Equal to
  // `steps` without lanes. steps / lane_steps is the lanes' efficiency; it depends on the
  // threads (which lanes a candidate shared), never a result.
  std::size_t lane_steps = 0;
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
// out[(i - begin) * cases + scenario], on the calling thread: through the lanes (tuner/lanes.hpp)
// in that order, each lane taking the next candidate as soon as its episode ends, when
// problem.lanes and both plugins offer them, else one evaluate_episode per candidate. A candidate
// that was in the lanes when a plugin threw runs again alone, and on the scalar path if the
// lanes throw for it alone too, so that its result never depends on the candidates beside it.
// True if lanes ran; *lane_steps (if given) gets what they paid (BatchResult::lane_steps).
TUNER_CORE_EXPORT bool evaluate_lane_group(const EvaluationProblem& problem,
                                           const Batch& candidates, std::size_t begin,
                                           std::size_t end, std::size_t scenario,
                                           std::span<EpisodeResult> out,
                                           std::size_t* lane_steps = nullptr);

// The serial reduction shared by every backend: per-candidate costs from the episodes, and the
// batch's steps (BatchResult; its lane steps are the backend's, LaneGrouping). A caller
// with constraints on the candidate itself rather than its episodes (the stability margins of
// the tuner tool) gives each candidate's normalized violation of them in `candidate_violation`
// (empty: none); it adds to the episodes' and makes the costs constrained (constraint.hpp).
TUNER_CORE_EXPORT void combine_costs(const EvaluationProblem& problem, BatchResult& result,
                                     std::span<const double> candidate_violation = {});

// run_jobs on the calling thread's oneTBB arena, the jobs in parallel (what a backend with an
// arena runs inside it).
TUNER_CORE_EXPORT void run_jobs_in_parallel(std::span<const std::function<void()>> jobs);

// The number of candidates the lanes run at once (kLaneWidth). A candidate's result does not
// depend on which candidates share its lanes, so a backend may split a batch anywhere; slices of
// a multiple of it keep the lanes full.
TUNER_CORE_EXPORT std::size_t lane_group_size();

// Evaluates candidates [begin, end) of `candidates` in every scenario of `problem`, writing
// episode (i - begin) * cases + j of `out` for candidate i and scenario j; `out` holds exactly
// (end - begin) * cases episodes (std::invalid_argument otherwise). Runs its episodes in parallel
// on the calling thread's oneTBB arena: with lanes, each thread runs the lanes of a scenario,
// taking candidates from one queue per scenario. Every backend evaluates with it, so a worker
// process computes exactly what the one-machine backend does. Returns the lane steps paid
// (BatchResult::lane_steps).
TUNER_CORE_EXPORT std::size_t evaluate_slice(const EvaluationProblem& problem,
                                             const Batch& candidates, std::size_t begin,
                                             std::size_t end, std::span<EpisodeResult> out);
// The same, starting the episodes expected to be longest first: expected_steps holds, in the
// layout of `out`, each episode's expected steps (LaneGrouping's forecast, for a backend that has
// one); empty, or of another size, for no forecast. Only when each result is ready, and what the
// lanes pay, depends on it, never the result.
TUNER_CORE_EXPORT std::size_t evaluate_slice(const EvaluationProblem& problem,
                                             const Batch& candidates, std::size_t begin,
                                             std::size_t end, std::span<EpisodeResult> out,
                                             std::span<const std::size_t> expected_steps);

struct ProblemDescription;  // tuner/problem_description.hpp
class PluginRegistry;       // tuner/registry.hpp

// The candidates a backend evaluated last, as it forecasts the next ones' steps from them
// (LaneGrouping): each one's row (search coordinates) and its steps in every scenario.
struct LaneForecast {
  std::size_t dim = 0, cases = 0;
  std::vector<double> rows;        // candidate-major, dim each
  std::vector<std::size_t> steps;  // candidate-major, cases each
  bool operator==(const LaneForecast&) const = default;
};

class TUNER_CORE_EXPORT Evaluator {
 public:
  virtual ~Evaluator();
  // Once per run, before the first batch: builds the local problem from the description
  // (build_evaluation_problem; its errors propagate) and, for a backend of several processes,
  // hands the description to them. A second call replaces the problem.
  virtual void prepare(const PluginRegistry& registry, const ProblemDescription& description) = 0;
  // The same with a problem built in this process from factories no description names (tests,
  // benchmarks, a caller's own controller); a backend whose workers are other processes cannot
  // send it and throws UsageError.
  virtual void prepare_local(EvaluationProblem problem) = 0;
  // A batch carries only candidates (search coordinates of the free parameters); `result` gets
  // one episode per (candidate, scenario) and the combined costs. Throws std::logic_error before
  // prepare.
  virtual void evaluate_batch(const Batch& candidates, BatchResult& result) = 0;
  // The local problem (the best candidate simulated again with a trajectory); std::logic_error
  // before prepare.
  const EvaluationProblem& problem() const;
  bool prepared() const { return prepared_; }
  virtual std::string backend() const = 0;
  virtual int threads() const = 0;

  // Runs independent jobs of this process (the best candidate's re-simulation, verification and
  // margins) on this backend's threads here: oneTBB's arena, or one after another by default.
  // Each job writes only its own outputs, so no result depends on the order or the threads; the
  // first job (by index) that threw has its exception rethrown once every job has ended.
  virtual void run_jobs(std::span<const std::function<void()>> jobs);

  // What the backend forecasts a candidate's steps from, to form its lane groups (LaneGrouping),
  // and the same given back when a run resumes; empty and ignored by a backend without one. It
  // decides what the lanes pay (BatchResult::lane_steps), never a result.
  virtual LaneForecast lane_forecast() const { return {}; }
  virtual void set_lane_forecast(LaneForecast /*forecast*/) {}

 protected:
  void set_problem(EvaluationProblem problem);

 private:
  EvaluationProblem problem_;
  bool prepared_ = false;
};

// oneTBB backend on a task arena of `threads` threads (0: all cores; at most all cores, and
// threads() says how many it uses). Both prepares build the problem in this process.
TUNER_CORE_EXPORT std::unique_ptr<Evaluator> make_tbb_evaluator(int threads);

}  // namespace tuner
