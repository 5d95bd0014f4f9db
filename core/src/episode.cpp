#include "tuner/episode.hpp"

#include <cmath>
#include <exception>
#include <limits>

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
  }
  return "unknown";
}

namespace {

bool finite(const State& s) {
  for (double v : s)
    if (!std::isfinite(v)) return false;
  return true;
}

MetricsAccumulator make_accumulator(const ReferenceProfile& ref) {
  const std::optional<double> size = step_size(ref);
  if (!size) return {std::nullopt, std::nullopt};
  return {ref.amplitude, *size};
}

// The step loop, compiled once with a sink and once without, so that an episode that records
// nothing tests for a sink nowhere. Leaves the steps taken in k; throws what the plugins throw.
template <bool kRecording>
void run_steps(const Plant& plant, Controller& controller, const Scenario& scenario,
               TrajectorySink* sink, EpisodeResult& result, MetricsAccumulator& metrics,
               std::size_t& k) {
  const std::size_t n = scenario.steps();
  const double dt = scenario.dt;
  const double theta_fall = scenario.theta_fall;
  const ReferenceProfile& reference = scenario.reference;
  State s = scenario.initial;
  for (;; ++k) {
    const double t = static_cast<double>(k) * dt;  // a product, never accumulated
    const Reference ref = reference.at(t);
    // Checked before the plant's limit, which would clamp an infinite voltage to Vmax.
    const double commanded = controller.update(t, s, ref);
    if (!std::isfinite(commanded)) {
      result.status = EpisodeStatus::failed;
      result.message = "controller returned a non-finite voltage (" + format_number(commanded) +
                       ") at t = " + format_number(t) + " s";
      return;
    }
    const double u = plant.limit_voltage(commanded);
    const double force = plant.disturbance(t);
    if constexpr (kRecording) sink->record(t, s, u, ref, force);
    const double e_x = ref.x - s[kX];
    if (k == n) {
      metrics.finish(t, e_x, s[kX], s[kTheta]);
      return;
    }
    metrics.command(commanded);
    metrics.add(t, dt, e_x, s[kX], s[kTheta], u);
    s = plant.step(s, {u, force}, dt);
    if (!finite(s) || std::abs(s[kTheta]) >= theta_fall) {
      result.status = EpisodeStatus::fell;
      ++k;
      const double t_fall = static_cast<double>(k) * dt;
      const Reference ref_fall = reference.at(t_fall);
      if (finite(s)) metrics.finish(t_fall, ref_fall.x - s[kX], s[kX], s[kTheta]);
      if constexpr (kRecording)
        sink->record(t_fall, s, std::numeric_limits<double>::quiet_NaN(), ref_fall,
                     plant.disturbance(t_fall));
      return;
    }
  }
}

}  // namespace

EpisodeResult run_episode(const Plant& plant, Controller& controller, const Scenario& scenario,
                          TrajectorySink* sink) {
  EpisodeResult result;
  MetricsAccumulator metrics = make_accumulator(scenario.reference);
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
