// The lane runner: one scenario for up to kLaneWidth candidates in lockstep, each lane's result
// what run_episode would give it (the same order of checks, the same messages), and the lane
// group evaluation that falls back to the scalar path.
#include <bit>
#include <cmath>
#include <cstdint>
#include <exception>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>

#include "episode_support.hpp"
#include "lane_metrics.hpp"
#include "tuner/error.hpp"
#include "tuner/evaluator.hpp"
#include "tuner/lanes.hpp"

namespace tuner {

PlantLanes::~PlantLanes() = default;
ControllerLanes::~ControllerLanes() = default;

const PlantLanes* Plant::lanes() const { return nullptr; }

std::unique_ptr<ControllerLanes> ControllerFactory::create_lanes(
    const ControllerSetup& /*setup*/) const {
  return nullptr;
}

std::size_t lane_group_size() { return kLaneWidth; }

namespace {

// What the engine writes into a lane kernel's outputs before each call: a NaN whose payload no
// arithmetic on the lanes' finite inputs produces, so that an active lane still holding it after
// the call is one the kernel did not write. Without the check such a lane keeps the previous
// step's value and gives a cost that looks right but is not.
constexpr std::uint64_t kUnwrittenBits = 0x7ff8'dead'0000'1a9eULL;

bool unwritten(double v) { return std::bit_cast<std::uint64_t>(v) == kUnwrittenBits; }

// Only the active lanes: the others keep the finite, harmless values the kernels are promised.
void fill_unwritten(LaneValues& values, const LaneMask& active) {
  for (std::size_t l = 0; l < kLaneWidth; ++l)
    if (active[l]) values[l] = std::bit_cast<double>(kUnwrittenBits);
}

// A lane kernel that left an active lane unwritten: the run ends (exit 3), since its other
// results cannot be trusted either. Not caught by the scalar fallback below.
class LaneKernelFault final : public RunError {
 public:
  LaneKernelFault(const std::string& plugin, const char* entry, std::size_t lane)
      : RunError(plugin + ", lanes " + entry + "(): did not write lane " + std::to_string(lane) +
                 " of the group (every active lane's output must be written)") {}
};

// The lanes of one group, with the per-lane bookkeeping of run_episode.
class LaneRun {
 public:
  LaneRun(const EvaluationProblem& problem, const Plant& plant, const Scenario& scenario,
          const LaneMask& active, std::span<EpisodeResult> results)
      : problem_(problem),
        plant_(plant),
        scenario_(scenario),
        at_(detail::state_indices(plant.shape())),
        active_(active),
        results_(results),
        states_{LaneState(plant.shape().size()), LaneState(plant.shape().size())},
        metrics_{detail::make_accumulator(scenario, plant.shape())},
        sums_(metrics_) {
    // An empty initial state is the plant's operating point, as in run_episode; one of another
    // size is refused there, so here it sends the group to the scalar path.
    if (!scenario.initial.empty() && scenario.initial.size() != s().size())
      throw std::length_error("the initial state does not fit the plant");
    const State initial =
        scenario.initial.empty() ? plant.shape().operating_point : scenario.initial;
    for (std::size_t l = 0; l < kLaneWidth; ++l)
      s().set_lane(l, active_[l] ? initial : plant.shape().operating_point);
  }

  // Throws what the plugins throw; the caller then discards every lane's result.
  void run(const PlantLanes& plant_lanes, ControllerLanes& controller) {
    const std::size_t n = scenario_.steps();
    const double dt = scenario_.dt;
    const double limit = scenario_.terminal_limit;
    const ReferenceProfile& reference = scenario_.reference;
    for (std::size_t k = 0; any_active(); ++k) {
      const double t = static_cast<double>(k) * dt;
      const Reference ref = reference.at(t);
      fill_unwritten(commanded_, active_);
      controller.update(t, s(), ref, active_, commanded_);
      for (std::size_t l = 0; l < kLaneWidth; ++l)
        if (active_[l] && unwritten(commanded_[l]))
          throw LaneKernelFault(problem_.controller_plugin, "update", l);
      for (std::size_t l = 0; l < kLaneWidth; ++l) {
        u_[l] = 0.0;
        if (!active_[l]) continue;
        const double c = commanded_[l];
        if (!std::isfinite(c)) {
          EpisodeResult& r = results_[l];
          r.status = EpisodeStatus::failed;
          r.message = detail::non_finite_input_message(c, t);
          end(l, k);
          continue;
        }
        u_[l] = plant_.limit_input(c);
      }
      const double disturbance = plant_.disturbance(t);
      const LaneValues& y = s()[at_.tracked];
      const LaneValues& w = s()[at_.watched];
      if (k == n) {  // every lane still running ends here
        for (std::size_t l = 0; l < kLaneWidth; ++l)
          if (active_[l]) {
            MetricsAccumulator& m = lane_metrics(l);
            m.finish(t, ref.value - y[l], y[l], w[l]);
            end(l, k);
          }
        return;
      }
      LaneValues e;
      for (std::size_t l = 0; l < kLaneWidth; ++l) e[l] = ref.value - y[l];
      sums_.add(t, dt, e, y, w, u_, commanded_);
      if (!any_active()) return;
      LaneState& next = states_[1 - current_];
      for (std::size_t i = 0; i < s().size(); ++i) fill_unwritten(next[i], active_);
      plant_lanes.step(s(), u_, disturbance, dt, next);
      current_ = 1 - current_;
      check_written();
      const std::vector<TerminalBound>& bounds = scenario_.terminal_bounds;
      for (std::size_t l = 0; l < kLaneWidth; ++l) {
        if (!active_[l]) continue;
        const bool past_limit = std::abs(s()[at_.watched][l]) >= limit;
        const std::size_t outside =
            bounds.empty()
                ? 0
                : detail::outside_bound(bounds, [this, l](std::size_t i) { return s()[i][l]; });
        if (!finite(l) || past_limit || outside < bounds.size())
          fall(l, k, past_limit || bounds.empty() ? 0 : bounds[outside].condition);
      }
    }
  }

 private:
  LaneState& s() { return states_[current_]; }
  const LaneState& s() const { return states_[current_]; }

  bool any_active() const {
    for (bool a : active_)
      if (a) return true;
    return false;
  }

  void check_written() const {
    for (std::size_t l = 0; l < kLaneWidth; ++l)
      for (std::size_t i = 0; active_[l] && i < s().size(); ++i)
        if (unwritten(s()[i][l])) throw LaneKernelFault(problem_.plant_plugin, "step", l);
  }

  bool finite(std::size_t l) const {
    for (std::size_t i = 0; i < s().size(); ++i)
      if (!std::isfinite(s()[i][l])) return false;
    return true;
  }

  // Lane l met end condition `condition` (or left the finite numbers: non_finite first, as in
  // run_episode) at the end of step k.
  void fall(std::size_t l, std::size_t k, std::size_t condition) {
    results_[l].status = finite(l) ? EpisodeStatus::fell : EpisodeStatus::non_finite;
    results_[l].ended_by = condition;
    const double t_end = static_cast<double>(k + 1) * scenario_.dt;
    MetricsAccumulator& m = lane_metrics(l);
    if (finite(l)) {
      const double y = s()[at_.tracked][l];
      m.finish(t_end, scenario_.reference.at(t_end).value - y, y, s()[at_.watched][l]);
    }
    end(l, k + 1);
  }

  // Lane l's scalar accumulator, holding its progress so far (for its last sample and its
  // metrics, once its episode ends).
  MetricsAccumulator& lane_metrics(std::size_t l) {
    if (!gathered_[l]) {
      metrics_.set_progress(sums_.progress(l));
      gathered_[l] = true;
    }
    return metrics_;
  }

  // Lane l's episode ended after `steps` steps: its result as run_episode gives it, and a
  // harmless state for the steps the other lanes still take.
  void end(std::size_t l, std::size_t steps) {
    EpisodeResult& r = results_[l];
    r.steps = steps;
    r.end_time = static_cast<double>(steps) * scenario_.dt;
    r.metrics = lane_metrics(l).metrics();
    detail::fail_if_metrics_not_finite(r);
    active_[l] = false;
    s().set_lane(l, plant_.shape().operating_point);
  }

  const EvaluationProblem& problem_;
  const Plant& plant_;
  const Scenario& scenario_;
  const detail::StateIndices at_;
  LaneMask active_;
  std::span<EpisodeResult> results_;
  // The state before and after a step, in turns (no copy of 800 bytes per step).
  std::array<LaneState, 2> states_;
  // One scalar accumulator, which each ending lane's progress passes through in turn (a lane
  // ends within one call of lane_metrics, finish and end), and the sums of every lane.
  MetricsAccumulator metrics_;
  detail::LaneMetrics sums_;
  std::array<bool, kLaneWidth> gathered_{};
  std::size_t current_ = 0;
  LaneValues commanded_, u_;
};

// The group on the lane interface; false if the plugins offer none for it. Throws what they
// throw.
bool run_lane_group(const EvaluationProblem& problem, const Batch& candidates, std::size_t begin,
                    std::size_t end, const ScenarioCase& c, std::span<EpisodeResult> results) {
  const PlantLanes* plant_lanes = c.plant->lanes();
  if (plant_lanes == nullptr) return false;
  const ControllerSetup setup{problem.model.get(), c.scenario.dt,
                              problem.model ? &problem.model->shape() : nullptr};
  const std::unique_ptr<ControllerLanes> controller = problem.controller->create_lanes(setup);
  if (!controller) return false;
  LaneMask active{};
  std::size_t accepted = kLaneWidth;  // the first lane whose gains the controller took
  for (std::size_t l = 0; l < end - begin; ++l) {
    try {
      controller->set_gains(l, candidates.row(begin + l));
      active[l] = true;
      if (accepted == kLaneWidth) accepted = l;
    } catch (const std::exception& e) {
      results[l].status = EpisodeStatus::failed;
      results[l].message = std::string("creating the controller: ") + e.what();
    } catch (...) {
      results[l].status = EpisodeStatus::failed;
      results[l].message = "creating the controller: an exception that is not a std::exception";
    }
  }
  if (accepted == kLaneWidth) return true;  // every candidate failed at creation
  // The other lanes run accepted gains, so that they compute ordinary numbers.
  for (std::size_t l = 0; l < kLaneWidth; ++l)
    if (!active[l]) controller->set_gains(l, candidates.row(begin + accepted));
  LaneRun(problem, *c.plant, c.scenario, active, results).run(*plant_lanes, *controller);
  return true;
}

}  // namespace

bool lanes_available(const EvaluationProblem& problem) {
  if (!problem.controller || problem.cases.empty()) return false;
  for (const ScenarioCase& c : problem.cases)
    if (!c.plant || c.plant->lanes() == nullptr) return false;
  try {
    const ControllerSetup setup{problem.model.get(), problem.cases.front().scenario.dt,
                                problem.model ? &problem.model->shape() : nullptr};
    return problem.controller->create_lanes(setup) != nullptr;
  } catch (...) {
    return false;
  }
}

bool evaluate_lane_group(const EvaluationProblem& problem, const Batch& candidates,
                         std::size_t begin, std::size_t end, std::size_t scenario,
                         std::span<EpisodeResult> out) {
  const std::size_t cases = problem.cases.size();
  const ScenarioCase& c = problem.cases[scenario];
  if (problem.lanes && end > begin && end - begin <= kLaneWidth) {
    std::array<EpisodeResult, kLaneWidth> results{};
    bool ran = false;
    try {
      ran = run_lane_group(problem, candidates, begin, end, c, results);
    } catch (const LaneKernelFault&) {
      throw;  // a kernel that runs but computes garbage: no fallback hides it
    } catch (...) {
      ran = false;  // the scalar path below says what went wrong, candidate by candidate
    }
    if (ran) {
      for (std::size_t i = begin; i < end; ++i)
        out[(i - begin) * cases + scenario] = std::move(results[i - begin]);
      return true;
    }
  }
  for (std::size_t i = begin; i < end; ++i)
    out[(i - begin) * cases + scenario] = evaluate_episode(problem, candidates.row(i), c);
  return false;
}

}  // namespace tuner
