#pragma once
// Metrics of an episode (docs/scenarios.md), accumulated sample by sample without allocating.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <optional>

#include "tuner/export.hpp"

namespace tuner {

// e is the tracking error r - y of the tracked output y = s[tracked_state], u the input; the
// watched state w is the plant's terminal state (the tracked one for a plant without terminal
// condition): its metrics are named ise_<name> and max_abs_<name> (a terminal state named angle:
// max_abs_angle).
struct EpisodeMetrics {
  double ise = 0.0;          // integral of e^2 dt
  double iae = 0.0;          // integral of |e| dt
  double itae = 0.0;         // integral of t |e| dt
  double ise_watched = 0.0;  // integral of w^2 dt
  // 2 % settling time and overshoot (percent of the step), only for step references. The
  // settling time is the first sample time after which every sample stays within 2 % of the step
  // size of the target; empty when the last sample is still outside (it never settled).
  std::optional<double> settling_time;  // s
  std::optional<double> overshoot;      // %
  double max_abs_watched = 0.0;         // max |w|
  double control_effort = 0.0;          // integral of u^2 dt
  double max_abs_u = 0.0;               // u applied: after the plant's input limit
  double max_abs_u_commanded = 0.0;     // u the controller asked for, before the limit
  double total_variation_u = 0.0;       // sum |u_k - u_{k-1}|: chattering
  double final_abs_error = 0.0;         // |e| at the last sample
  // The tail: the last 20 % of the episode (TailWindow). Largest |e| over it (the |e| of the last
  // sample when the episode ended before it); 1 when the episode ran to its end and |e| stayed
  // within the settling band over the whole tail, else 0. A 10-s ISE cannot see gains that fail
  // at 11 s; these tell a search whether the response is still moving when the episode ends.
  double tail_abs_error = 0.0;  // max |e| over the tail
  double settled = 0.0;         // 1 or 0
};

// Where the tail starts and ends and the band |e| must stay within there (tracked output units).
// The default has no tail: tail_abs_error is then the last |e| and settled 0.
struct TailWindow {
  double start = HUGE_VAL;  // s: samples at t >= start are the tail
  double end = HUGE_VAL;    // s: the episode's end; settled needs a sample there
  double band = 0.0;        // |e| <= band over the tail: settled
  // A reference that never holds still (a sine) has no settling: there settled means the error
  // has stopped growing, its largest |e| over the tail at most `band` above that of the equally
  // long window before it.
  bool steady_periodic = false;
};

// The fraction of an episode (or a verification horizon) its tail is: the last 20 %.
inline constexpr double kTailFraction = 0.2;

// Errors are integrated with the trapezoidal rule over the samples t_k; the input, held over
// each step, exactly (u_k^2 dt per step).
class TUNER_CORE_EXPORT MetricsAccumulator {
 public:
  // For a step reference: its final value and its size (final minus initial x_d), which set the
  // settling band and the overshoot; nullopt for references that are no step.
  MetricsAccumulator(std::optional<double> step_target, std::optional<double> step_size,
                     TailWindow tail = {});

  // The per-sample members are defined below, in this header, so that the episode loop inlines
  // them (a call per sample across the library's exported symbols costs more than their work).

  // One sample at t_k: tracking error, tracked output, watched state and the input held from
  // t_k to t_k + dt.
  void add(double t, double dt, double e, double y, double w, double u);
  // The input the controller commanded for the step add() holds (before the plant's limit).
  void command(double commanded);
  // The last sample (t = end of the episode); its input is not held over any step.
  void finish(double t, double e, double y, double w);

  // The metrics of the samples so far (settling time and overshoot are made here, not per sample).
  EpisodeMetrics metrics() const;

 private:
  void add_sample(double t, double e, double y, double w);
  EpisodeMetrics m_;
  // The step reference, decided once: per sample only plain doubles are read.
  bool step_metrics_ = false;  // a step reference of non-zero size
  double step_target_ = 0.0, step_abs_size_ = 0.0, step_sign_ = 0.0, band_ = 0.0;
  bool have_sample_ = false;
  double t_prev_ = 0.0, abs_e_prev_ = 0.0, e2_prev_ = 0.0, w2_prev_ = 0.0;
  bool have_u_ = false;
  double u_prev_ = 0.0;
  double max_excess_ = 0.0;        // largest (y - target) * sign(step size)
  bool in_band_ = false;           // the last sample was within the settling band
  double settle_candidate_ = 0.0;  // if so: the first sample time of the current in-band run
  TailWindow tail_;
  bool in_tail_ = false;     // a sample of the tail was seen
  double tail_max_ = 0.0;    // largest |e| over the tail so far
  double before_max_ = 0.0;  // largest |e| over the window before it (steady_periodic)
  double last_t_ = 0.0;      // the last sample's time
};

inline void MetricsAccumulator::add_sample(double t, double e, double y, double w) {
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
  last_t_ = t;
  if (t >= tail_.start) {
    in_tail_ = true;
    tail_max_ = std::max(tail_max_, abs_e);
  } else if (t >= 2.0 * tail_.start - tail_.end) {
    before_max_ = std::max(before_max_, abs_e);
  }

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

inline void MetricsAccumulator::add(double t, double dt, double e, double y, double w, double u) {
  add_sample(t, e, y, w);
  m_.control_effort += u * u * dt;
  m_.max_abs_u = std::max(m_.max_abs_u, std::abs(u));
  if (have_u_) m_.total_variation_u += std::abs(u - u_prev_);
  have_u_ = true;
  u_prev_ = u;
}

inline void MetricsAccumulator::command(double commanded) {
  m_.max_abs_u_commanded = std::max(m_.max_abs_u_commanded, std::abs(commanded));
}

inline void MetricsAccumulator::finish(double t, double e, double y, double w) {
  add_sample(t, e, y, w);
}

}  // namespace tuner
