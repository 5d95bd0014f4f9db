#pragma once
// MetricsAccumulator's per-sample work for every lane of a group at once (the lane runner,
// lane_evaluation.cpp): the sums and maxima of all kLaneWidth lanes as rows of LaneValues, so
// that one sample of the group is a few vector operations instead of kLaneWidth scalar calls.
// Each lane does the scalar accumulator's operations in the same order, so its sums have the
// bits the scalar episode's would; an ended lane's progress goes back into its scalar
// accumulator (MetricsAccumulator::set_progress), which makes its metrics as before.
#include <cstddef>

#include "tuner/lanes.hpp"
#include "tuner/metrics.hpp"

namespace tuner::detail {

class LaneMetrics {
 public:
  // Every lane starts as `like` (a fresh accumulator of the scenario), with its constants.
  explicit LaneMetrics(const MetricsAccumulator& like);

  // MetricsAccumulator::command(commanded[l]) then add(t, dt, e[l], y[l], w[l], u[l]) for every
  // lane, ended and unfilled ones too (their sums are never read after they end). All lanes
  // share t: they start together.
  void add(double t, double dt, const LaneValues& e, const LaneValues& y, const LaneValues& w,
           const LaneValues& u, const LaneValues& commanded);

  // Lane l's progress, as its scalar accumulator would hold it.
  MetricsAccumulator::Progress progress(std::size_t l) const;

 private:
  // EpisodeMetrics' sums and maxima, then the accumulator's per-lane state (Progress).
  LaneValues ise_, iae_, itae_, ise_watched_, max_abs_watched_, final_abs_error_;
  LaneValues control_effort_, max_abs_u_, max_abs_u_commanded_, total_variation_u_;
  LaneValues abs_e_prev_, e2_prev_, w2_prev_, u_prev_, max_excess_, settle_candidate_;
  LaneValues in_band_;  // 1 or 0: a double, so that the select vectorizes
  LaneValues tail_max_, before_max_;
  // The same for every lane (they all take the same samples).
  bool have_sample_ = false, have_u_ = false, in_tail_ = false;
  double t_prev_ = 0.0, last_t_ = 0.0;
  // The scenario's constants.
  bool step_metrics_;
  double step_target_, step_sign_, band_;
  TailWindow tail_;
};

}  // namespace tuner::detail
