#include "tuner/metrics.hpp"

#include <algorithm>
#include <cmath>

namespace tuner {

MetricsAccumulator::MetricsAccumulator(std::optional<double> step_target,
                                       std::optional<double> step_size, TailWindow tail)
    : step_metrics_(step_target && step_size && *step_size != 0.0), tail_(tail) {
  if (!step_metrics_) return;
  step_target_ = *step_target;
  step_abs_size_ = std::abs(*step_size);
  step_sign_ = *step_size > 0.0 ? 1.0 : -1.0;
  band_ = 0.02 * step_abs_size_;
}

EpisodeMetrics MetricsAccumulator::metrics() const {
  const Progress& p = p_;
  EpisodeMetrics m = p.m;
  m.tail_abs_error = p.in_tail ? p.tail_max : p.m.final_abs_error;
  // The end is n * dt as the episode computes its last sample's time: compared exactly.
  const bool reached_end = p.have_sample && p.last_t >= tail_.end;
  const double allowed = tail_.steady_periodic ? p.before_max + tail_.band : tail_.band;
  m.settled = p.in_tail && reached_end && p.tail_max <= allowed ? 1.0 : 0.0;
  if (step_metrics_ && p.have_sample) {
    if (p.in_band) m.settling_time = p.settle_candidate;
    m.overshoot = 100.0 * p.max_excess / step_abs_size_;
  }
  return m;
}

}  // namespace tuner
