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

void MetricsAccumulator::add_sample(double t, double e, double y, double w) {
  const double abs_e = std::abs(e);
  const double e2 = e * e;
  const double w2 = w * w;
  if (have_sample_) {
    const double h = t - t_prev_;
    m_.ise += 0.5 * h * (e2_prev_ + e2);
    m_.iae += 0.5 * h * (abs_e_prev_ + abs_e);
    m_.itae += 0.5 * h * (t_prev_ * abs_e_prev_ + t * abs_e);
    m_.ise_watched += 0.5 * h * (w2_prev_ + w2);
  }
  have_sample_ = true;
  t_prev_ = t;
  abs_e_prev_ = abs_e;
  e2_prev_ = e2;
  w2_prev_ = w2;
  m_.max_abs_watched = std::max(m_.max_abs_watched, std::abs(w));
  m_.final_abs_error = abs_e;

  if (step_metrics_) {
    const double error_to_target = y - step_target_;
    if (std::abs(error_to_target) > band_) {
      in_band_ = false;
    } else if (!in_band_) {
      in_band_ = true;
      settle_candidate_ = t;
    }
    max_excess_ = std::max(max_excess_, error_to_target * step_sign_);
  }
}

void MetricsAccumulator::add(double t, double dt, double e, double y, double w, double u) {
  add_sample(t, e, y, w);
  m_.control_effort += u * u * dt;
  m_.max_abs_u = std::max(m_.max_abs_u, std::abs(u));
  if (have_u_) m_.total_variation_u += std::abs(u - u_prev_);
  have_u_ = true;
  u_prev_ = u;
}

void MetricsAccumulator::command(double commanded) {
  m_.max_abs_u_commanded = std::max(m_.max_abs_u_commanded, std::abs(commanded));
}

void MetricsAccumulator::finish(double t, double e, double y, double w) {
  add_sample(t, e, y, w);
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
