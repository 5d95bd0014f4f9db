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
  if (ref.kind != ReferenceProfile::Kind::step) return {std::nullopt, std::nullopt};
  // The step's size as seen by the robot: from x_d before the step (or the start, x = 0, when
  // the step is at t = 0) to its final value.
  const double before = ref.start > 0.0 ? ref.offset : 0.0;
  return {ref.amplitude, ref.amplitude - before};
}

}  // namespace

EpisodeResult run_episode(const Plant& plant, Controller& controller, const Scenario& scenario,
                          TrajectorySink* sink) {
  EpisodeResult result;
  MetricsAccumulator metrics = make_accumulator(scenario.reference);
  const std::size_t n = scenario.steps();
  const double dt = scenario.dt;
  State s = scenario.initial;
  std::size_t k = 0;
  try {
    for (;; ++k) {
      const double t = static_cast<double>(k) * dt;  // a product, never accumulated
      const Reference ref = scenario.reference.at(t);
      // Checked before the plant's limit, which would clamp an infinite voltage to Vmax.
      const double commanded = controller.update(t, s, ref);
      if (!std::isfinite(commanded)) {
        result.status = EpisodeStatus::failed;
        result.message = "controller returned a non-finite voltage (" + format_number(commanded) +
                         ") at t = " + format_number(t) + " s";
        break;
      }
      const double u = plant.limit_voltage(commanded);
      const double force = plant.disturbance(t);
      if (sink) sink->record(t, s, u, ref, force);
      const double e_x = ref.x - s[kX];
      if (k == n) {
        metrics.finish(t, e_x, s[kX], s[kTheta]);
        break;
      }
      metrics.add(t, dt, e_x, s[kX], s[kTheta], u);
      s = plant.step(s, {u, force}, dt);
      if (!finite(s) || std::abs(s[kTheta]) >= scenario.theta_fall) {
        result.status = EpisodeStatus::fell;
        ++k;
        const double t_fall = static_cast<double>(k) * dt;
        const Reference ref_fall = scenario.reference.at(t_fall);
        if (finite(s)) metrics.finish(t_fall, ref_fall.x - s[kX], s[kX], s[kTheta]);
        if (sink)
          sink->record(t_fall, s, std::numeric_limits<double>::quiet_NaN(), ref_fall,
                       plant.disturbance(t_fall));
        break;
      }
    }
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
