#include "tuner/episode.hpp"

#include <cmath>
#include <exception>
#include <limits>
#include <new>
#include <type_traits>
#include <utility>

#include "episode_support.hpp"
#include "tuner/error.hpp"
#include "tuner/format.hpp"

namespace tuner {

const char* to_string(EpisodeStatus status) {
  switch (status) {
    case EpisodeStatus::completed:
      return "completed";
    case EpisodeStatus::fell:
      return "fell";
    case EpisodeStatus::failed:
      return "failed";
    case EpisodeStatus::non_finite:
      return "non-finite";
  }
  return "unknown";
}

std::string end_verb(const EpisodeResult& result, const PlantShape& shape) {
  switch (result.status) {
    case EpisodeStatus::fell: {
      const std::vector<TerminalWindow> ends = end_conditions(shape);
      return result.ended_by < ends.size() ? ends[result.ended_by].what : "ended";
    }
    case EpisodeStatus::non_finite:
      return "became non-finite";
    case EpisodeStatus::failed:
      return "failed";
    case EpisodeStatus::completed:
      break;
  }
  return "completed";
}

namespace {

// Every element finite, without a branch per element: the loop asks this every step, and the
// answer is almost always yes.
bool finite(const State& s) {
  bool all = true;
  for (double v : s) all &= std::isfinite(v);
  return all;
}

// The step loop, compiled once with a sink and once without, so that an episode that records
// nothing tests for a sink nowhere. Leaves the steps taken in k; throws what the plugins throw.
template <bool kRecording>
void run_steps(const Plant& plant, Controller& controller, const Scenario& scenario,
               TrajectorySink* sink, EpisodeResult& result, MetricsAccumulator& metrics,
               std::size_t& k) {
  const std::size_t n = scenario.steps();
  const double dt = scenario.dt;
  const detail::StateIndices at = detail::state_indices(plant.shape());
  const double limit = scenario.terminal_limit;  // +inf without a terminal condition
  const std::vector<TerminalBound>& bounds = scenario.terminal_bounds;
  const ReferenceProfile& reference = scenario.reference;
  // An empty initial state is the plant's operating point (a scenario not fitted to the plant).
  // Two states the loop alternates between: the plant's step writes the next one in place (a
  // returned prvalue initializes its object directly), where `s = plant.step(...)` copied all
  // kMaxStateDim values through the stack on the episode's critical path, every step.
  State first = scenario.initial.empty() ? plant.shape().operating_point : scenario.initial;
  State second;
  State* current = &first;
  State* next = &second;
  if (current->size() != plant.shape().size())
    throw UsageError("the initial state has " + std::to_string(current->size()) +
                     " values, the plant has " + std::to_string(plant.shape().size()) + " states");
  // A plant that keeps state of its own (an FMU) steps through its episode object.
  const std::unique_ptr<PlantEpisode> episode = plant.start_episode(*current);
  for (;; ++k) {
    const State& s = *current;
    const double t = static_cast<double>(k) * dt;  // a product, never accumulated
    const Reference ref = reference.at(t);
    // Checked before the plant's limit, which would clamp an infinite input to its bound.
    const double commanded = controller.update(t, s, ref);
    if (!std::isfinite(commanded)) {
      result.status = EpisodeStatus::failed;
      result.message = detail::non_finite_input_message(commanded, t);
      return;
    }
    const double u = plant.limit_input(commanded);
    const double disturbance = plant.disturbance(t);
    if constexpr (kRecording) sink->record(t, s, u, ref, disturbance);
    const double e = ref.value - s[at.tracked];
    if (k == n) {
      metrics.finish(t, e, s[at.tracked], s[at.watched]);
      return;
    }
    metrics.command(commanded);
    metrics.add(t, dt, e, s[at.tracked], s[at.watched], u);
    // Constructing over the old value ends its lifetime, which needs no destructor.
    static_assert(std::is_trivially_destructible_v<State>);
    ::new (static_cast<void*>(next)) State(episode ? episode->step(s, {u, disturbance}, t, dt)
                                                   : plant.step(s, {u, disturbance}, dt));
    std::swap(current, next);
    const State& stepped = *current;
    const bool is_finite = finite(stepped);
    const bool past_limit = std::abs(stepped[at.watched]) >= limit;
    const std::size_t outside =
        bounds.empty()
            ? 0
            : detail::outside_bound(bounds, [&stepped](std::size_t i) { return stepped[i]; });
    if (!is_finite || past_limit || outside < bounds.size()) {
      // Non-finite first: a NaN state is the plant's numbers failing, not one of its events.
      result.status = !is_finite ? EpisodeStatus::non_finite : EpisodeStatus::fell;
      result.ended_by = past_limit ? 0 : bounds.empty() ? 0 : bounds[outside].condition;
      ++k;
      const double t_end = static_cast<double>(k) * dt;
      const Reference ref_end = reference.at(t_end);
      if (is_finite)
        metrics.finish(t_end, ref_end.value - stepped[at.tracked], stepped[at.tracked],
                       stepped[at.watched]);
      if constexpr (kRecording)
        sink->record(t_end, stepped, std::numeric_limits<double>::quiet_NaN(), ref_end,
                     plant.disturbance(t_end));
      return;
    }
  }
}

}  // namespace

namespace detail {

MetricsAccumulator make_accumulator(const Scenario& scenario, const PlantShape& shape) {
  const ReferenceProfile& ref = scenario.reference;
  const std::optional<double> size = step_size(ref, initial_output(scenario, shape));
  if (!size) return {std::nullopt, std::nullopt, tail_window(scenario, shape)};
  return {ref.amplitude, *size, tail_window(scenario, shape)};
}

StateIndices state_indices(const PlantShape& shape) {
  const std::size_t tracked = shape.tracked_state;
  return {tracked, shape.terminal ? shape.terminal->state : tracked};
}

std::string non_finite_input_message(double commanded, double t) {
  return "controller returned a non-finite input (" + format_number(commanded) +
         ") at t = " + format_number(t) + " s";
}

}  // namespace detail

double initial_output(const Scenario& scenario, const PlantShape& shape) {
  const State& initial = scenario.initial.empty() ? shape.operating_point : scenario.initial;
  const std::size_t tracked = shape.tracked_state;
  return tracked < initial.size() ? initial[tracked] : 0.0;
}

TailWindow tail_window(const Scenario& scenario, const PlantShape& shape) {
  const ReferenceProfile& ref = scenario.reference;
  const std::optional<double> size = step_size(ref, initial_output(scenario, shape));
  const double scale = size && *size != 0.0            ? std::abs(*size)
                       : !size && ref.amplitude != 0.0 ? std::abs(ref.amplitude)
                                                       : 1.0;
  TailWindow tail;
  tail.end = static_cast<double>(scenario.steps()) * scenario.dt;  // as the loop's last t_k
  tail.start = (1.0 - kTailFraction) * tail.end;
  tail.band = 0.02 * scale;
  tail.steady_periodic = !size;  // a sine
  return tail;
}

EpisodeResult run_episode(const Plant& plant, Controller& controller, const Scenario& scenario,
                          TrajectorySink* sink) {
  EpisodeResult result;
  MetricsAccumulator metrics = detail::make_accumulator(scenario, plant.shape());
  const double dt = scenario.dt;
  std::size_t k = 0;
  try {
    if (sink)
      run_steps<true>(plant, controller, scenario, sink, result, metrics, k);
    else
      run_steps<false>(plant, controller, scenario, sink, result, metrics, k);
  } catch (const std::exception& e) {
    result.status = EpisodeStatus::failed;
    result.message = "at t = " + format_number(static_cast<double>(k) * dt) + " s: " + e.what();
  } catch (...) {
    result.status = EpisodeStatus::failed;
    result.message = "at t = " + format_number(static_cast<double>(k) * dt) +
                     " s: an exception that is not a std::exception";
  }
  result.steps = k;
  result.end_time = static_cast<double>(k) * dt;
  result.metrics = metrics.metrics();
  return result;
}

}  // namespace tuner
