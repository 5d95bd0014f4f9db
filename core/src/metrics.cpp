#include "tuner/metrics.hpp"

#include <algorithm>
#include <cmath>

namespace tuner {

MetricsAccumulator::MetricsAccumulator(std::optional<double> step_target,
                                       std::optional<double> step_size)
    : step_metrics_(step_target && step_size && *step_size != 0.0) {
  if (!step_metrics_) return;
  step_target_ = *step_target;
  step_abs_size_ = std::abs(*step_size);
  step_sign_ = *step_size > 0.0 ? 1.0 : -1.0;
  band_ = 0.02 * step_abs_size_;
}

EpisodeMetrics MetricsAccumulator::metrics() const {
  EpisodeMetrics m = m_;
  if (step_metrics_ && have_sample_) {
    if (in_band_) m.settling_time = settle_candidate_;
    m.overshoot = 100.0 * max_excess_ / step_abs_size_;
  }
  return m;
}

}  // namespace tuner
