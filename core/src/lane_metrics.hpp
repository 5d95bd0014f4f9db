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

  // MetricsAccumulator::command(commanded[l]) then add(t[l], dt, e[l], y[l], w[l], u[l]) for
  // every lane, ended and unfilled ones too (their sums are never read after they end, and a
  // lane that starts again is reset). Each lane at its own time t[l].
  void add(const LaneValues& t, double dt, const LaneValues& e, const LaneValues& y,
           const LaneValues& w, const LaneValues& u, const LaneValues& commanded);

  // Lane l starts a new episode: its sums and state as a fresh accumulator's.
  void reset_lane(std::size_t l);

  // Lane l's progress, as its scalar accumulator would hold it.
  MetricsAccumulator::Progress progress(std::size_t l) const;

 private:
  // EpisodeMetrics' sums and maxima, then the accumulator's per-lane state (Progress).
  LaneValues ise_, iae_, itae_, ise_watched_, max_abs_watched_, final_abs_error_;
  LaneValues control_effort_, max_abs_u_, max_abs_u_commanded_, total_variation_u_;
  LaneValues abs_e_prev_, e2_prev_, w2_prev_, u_prev_, max_excess_, settle_candidate_;
  LaneValues tail_max_, before_max_, t_prev_, last_t_;
  // 1 or 0: doubles, so that the selects vectorize.
  LaneValues in_band_, have_sample_, have_u_, in_tail_;
  // The scenario's constants.
  bool step_metrics_;
  double step_target_, step_sign_, band_;
  TailWindow tail_;
};

}  // namespace tuner::detail
