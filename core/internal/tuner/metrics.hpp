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

  // Everything the samples so far have changed, which the lane runner keeps lane by lane in its
  // own layout (core/src/lane_metrics.hpp) and hands back for an ended lane's metrics.
  struct Progress {
    EpisodeMetrics m;  // the sums and maxima (the fields metrics() does not make)
    bool have_sample = false;
    double t_prev = 0.0, abs_e_prev = 0.0, e2_prev = 0.0, w2_prev = 0.0;
    bool have_u = false;
    double u_prev = 0.0;
    double max_excess = 0.0;        // largest (y - target) * sign(step size)
    bool in_band = false;           // the last sample was within the settling band
    double settle_candidate = 0.0;  // if so: the first sample time of the current in-band run
    bool in_tail = false;           // a sample of the tail was seen
    double tail_max = 0.0;          // largest |e| over the tail so far
    double before_max = 0.0;        // largest |e| over the window before it (steady_periodic)
    double last_t = 0.0;            // the last sample's time
  };
  const Progress& progress() const { return p_; }
  void set_progress(const Progress& p) { p_ = p; }

  // The constants of the step reference and the tail, as the constructor decided them.
  bool step_metrics() const { return step_metrics_; }
  double step_target() const { return step_target_; }
  double step_sign() const { return step_sign_; }
  double band() const { return band_; }
  const TailWindow& tail() const { return tail_; }

 private:
  void add_sample(double t, double e, double y, double w);
  Progress p_;
  // The step reference, decided once: per sample only plain doubles are read.
  bool step_metrics_ = false;  // a step reference of non-zero size
  double step_target_ = 0.0, step_abs_size_ = 0.0, step_sign_ = 0.0, band_ = 0.0;
  TailWindow tail_;
};

inline void MetricsAccumulator::add_sample(double t, double e, double y, double w) {
  Progress& p = p_;
  const double abs_e = std::abs(e);
  const double e2 = e * e;
  const double w2 = w * w;
  if (p.have_sample) {
    const double h = t - p.t_prev;
    p.m.ise += 0.5 * h * (p.e2_prev + e2);
    p.m.iae += 0.5 * h * (p.abs_e_prev + abs_e);
    p.m.itae += 0.5 * h * (p.t_prev * p.abs_e_prev + t * abs_e);
    p.m.ise_watched += 0.5 * h * (p.w2_prev + w2);
  }
  p.have_sample = true;
  p.t_prev = t;
  p.abs_e_prev = abs_e;
  p.e2_prev = e2;
  p.w2_prev = w2;
  p.m.max_abs_watched = std::max(p.m.max_abs_watched, std::abs(w));
  p.m.final_abs_error = abs_e;
  p.last_t = t;
  if (t >= tail_.start) {
    p.in_tail = true;
    p.tail_max = std::max(p.tail_max, abs_e);
  } else if (t >= 2.0 * tail_.start - tail_.end) {
    p.before_max = std::max(p.before_max, abs_e);
  }

  if (step_metrics_) {
    const double error_to_target = y - step_target_;
    if (std::abs(error_to_target) > band_) {
      p.in_band = false;
    } else if (!p.in_band) {
      p.in_band = true;
      p.settle_candidate = t;
    }
    p.max_excess = std::max(p.max_excess, error_to_target * step_sign_);
  }
}

inline void MetricsAccumulator::add(double t, double dt, double e, double y, double w, double u) {
  add_sample(t, e, y, w);
  Progress& p = p_;
  p.m.control_effort += u * u * dt;
  p.m.max_abs_u = std::max(p.m.max_abs_u, std::abs(u));
  if (p.have_u) p.m.total_variation_u += std::abs(u - p.u_prev);
  p.have_u = true;
  p.u_prev = u;
}

inline void MetricsAccumulator::command(double commanded) {
  p_.m.max_abs_u_commanded = std::max(p_.m.max_abs_u_commanded, std::abs(commanded));
}

inline void MetricsAccumulator::finish(double t, double e, double y, double w) {
  add_sample(t, e, y, w);
}

}  // namespace tuner
