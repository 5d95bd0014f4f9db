#pragma once
// Metrics of an episode (docs/scenarios.md), accumulated sample by sample without allocating.
#include <cstddef>
#include <optional>
#include "tuner/export.hpp"

namespace tuner {

struct EpisodeMetrics {
  double ise = 0.0;        // integral of e_x^2 dt (m^2 s)
  double iae = 0.0;        // integral of |e_x| dt (m s)
  double itae = 0.0;       // integral of t |e_x| dt (m s^2)
  double ise_theta = 0.0;  // integral of theta^2 dt (rad^2 s)
  // 2 % settling time and overshoot (percent of the step), only for step references. The
  // settling time is the first sample time after which every sample stays within 2 % of the step
  // size of the target; empty when the last sample is still outside (it never settled).
  std::optional<double> settling_time;  // s
  std::optional<double> overshoot;      // %
  double max_abs_theta = 0.0;           // rad
  double control_effort = 0.0;          // integral of Va^2 dt (V^2 s)
  double max_abs_u = 0.0;               // V applied: after the plant's limit (Vmax)
  double max_abs_u_commanded = 0.0;     // V the controller asked for, before the limit
  double total_variation_u = 0.0;       // sum |Va_k - Va_{k-1}| (V): chattering
  double final_abs_error = 0.0;         // |e_x| at the last sample (m)
};

// Errors are integrated with the trapezoidal rule over the samples t_k; the voltage, held over
// each step, exactly (Va_k^2 dt per step).
class TUNER_CORE_EXPORT MetricsAccumulator {
 public:
  // For a step reference: its final value and its size (final minus initial x_d), which set the
  // settling band and the overshoot; nullopt for references that are no step.
  MetricsAccumulator(std::optional<double> step_target, std::optional<double> step_size);

  // One sample at t_k: position error, position, tilt and the voltage held from t_k to t_k + dt.
  void add(double t, double dt, double e_x, double x, double theta, double u);
  // The voltage the controller commanded for the step add() holds (before the plant's limit).
  void command(double commanded);
  // The last sample (t = end of the episode); its voltage is not held over any step.
  void finish(double t, double e_x, double x, double theta);

  // The metrics of the samples so far (settling time and overshoot are made here, not per sample).
  EpisodeMetrics metrics() const;

 private:
  void add_sample(double t, double e_x, double x, double theta);
  EpisodeMetrics m_;
  // The step reference, decided once: per sample only plain doubles are read.
  bool step_metrics_ = false;  // a step reference of non-zero size
  double step_target_ = 0.0, step_abs_size_ = 0.0, step_sign_ = 0.0, band_ = 0.0;
  bool have_sample_ = false;
  double t_prev_ = 0.0, abs_e_prev_ = 0.0, e2_prev_ = 0.0, theta2_prev_ = 0.0;
  bool have_u_ = false;
  double u_prev_ = 0.0;
  double max_excess_ = 0.0;        // largest (x - target) * sign(step size)
  bool in_band_ = false;           // the last sample was within the settling band
  double settle_candidate_ = 0.0;  // if so: the first sample time of the current in-band run
};

}  // namespace tuner
