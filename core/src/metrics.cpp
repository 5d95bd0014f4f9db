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
  EpisodeMetrics m = m_;
  m.tail_abs_error = in_tail_ ? tail_max_ : m_.final_abs_error;
  // The end is n * dt as the episode computes its last sample's time: compared exactly.
  const bool reached_end = have_sample_ && last_t_ >= tail_.end;
  const double allowed = tail_.steady_periodic ? before_max_ + tail_.band : tail_.band;
  m.settled = in_tail_ && reached_end && tail_max_ <= allowed ? 1.0 : 0.0;
  if (step_metrics_ && have_sample_) {
    if (in_band_) m.settling_time = settle_candidate_;
    m.overshoot = 100.0 * max_excess_ / step_abs_size_;
  }
  return m;
}

}  // namespace tuner
