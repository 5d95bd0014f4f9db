#include "lane_metrics.hpp"

#include <cmath>

namespace tuner::detail {

LaneMetrics::LaneMetrics(const MetricsAccumulator& like)
    : step_metrics_(like.step_metrics()),
      step_target_(like.step_target()),
      step_sign_(like.step_sign()),
      band_(like.band()),
      tail_(like.tail()) {}

namespace {

// std::max(a, b) as it is written: b only if a < b (so a NaN b leaves a).
inline double max_of(double a, double b) { return a < b ? b : a; }

}  // namespace

// Plain loops over the lanes, which GCC vectorizes; compiled for AVX-512F, AVX2 and the baseline
// with -ffp-contract=off (core/CMakeLists.txt), so that every variant, and each lane, gives the
// scalar accumulator's bits (inline in tuner/metrics.hpp, whose order this follows).
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
__attribute__((target_clones("avx512f", "avx2", "default")))
#endif
void LaneMetrics::add(const LaneValues& t, double dt, const LaneValues& e, const LaneValues& y,
                      const LaneValues& w, const LaneValues& u, const LaneValues& commanded) {
  const double before_tail_start = 2.0 * tail_.start - tail_.end;
  for (std::size_t l = 0; l < kLaneWidth; ++l) {
    const double tl = t[l];
    const bool have_sample = have_sample_[l] != 0.0, have_u = have_u_[l] != 0.0;
    const double h = tl - t_prev_[l];
    const bool tail = tl >= tail_.start;
    const bool before_tail = !tail && tl >= before_tail_start;
    max_abs_u_commanded_[l] = max_of(max_abs_u_commanded_[l], std::abs(commanded[l]));
    const double abs_e = std::abs(e[l]);
    const double e2 = e[l] * e[l];
    const double w2 = w[l] * w[l];
    // The first sample of an episode adds no area (selects rather than branches: one episode
    // per lane, each at its own sample).
    ise_[l] = have_sample ? ise_[l] + 0.5 * h * (e2_prev_[l] + e2) : ise_[l];
    iae_[l] = have_sample ? iae_[l] + 0.5 * h * (abs_e_prev_[l] + abs_e) : iae_[l];
    itae_[l] =
        have_sample ? itae_[l] + 0.5 * h * (t_prev_[l] * abs_e_prev_[l] + tl * abs_e) : itae_[l];
    ise_watched_[l] =
        have_sample ? ise_watched_[l] + 0.5 * h * (w2_prev_[l] + w2) : ise_watched_[l];
    abs_e_prev_[l] = abs_e;
    e2_prev_[l] = e2;
    w2_prev_[l] = w2;
    max_abs_watched_[l] = max_of(max_abs_watched_[l], std::abs(w[l]));
    final_abs_error_[l] = abs_e;
    tail_max_[l] = tail ? max_of(tail_max_[l], abs_e) : tail_max_[l];
    before_max_[l] = before_tail ? max_of(before_max_[l], abs_e) : before_max_[l];
    if (step_metrics_) {
      const double error_to_target = y[l] - step_target_;
      const bool outside = std::abs(error_to_target) > band_;
      const bool enters = !outside && in_band_[l] == 0.0;
      settle_candidate_[l] = enters ? tl : settle_candidate_[l];
      in_band_[l] = outside ? 0.0 : 1.0;
      max_excess_[l] = max_of(max_excess_[l], error_to_target * step_sign_);
    }
    const double ul = u[l];
    control_effort_[l] += ul * ul * dt;
    max_abs_u_[l] = max_of(max_abs_u_[l], std::abs(ul));
    total_variation_u_[l] =
        have_u ? total_variation_u_[l] + std::abs(ul - u_prev_[l]) : total_variation_u_[l];
    u_prev_[l] = ul;
    have_sample_[l] = have_u_[l] = 1.0;
    in_tail_[l] = in_tail_[l] != 0.0 || tail ? 1.0 : 0.0;
    t_prev_[l] = last_t_[l] = tl;
  }
}

void LaneMetrics::reset_lane(std::size_t l) {
  for (LaneValues* v : {&ise_,
                        &iae_,
                        &itae_,
                        &ise_watched_,
                        &max_abs_watched_,
                        &final_abs_error_,
                        &control_effort_,
                        &max_abs_u_,
                        &max_abs_u_commanded_,
                        &total_variation_u_,
                        &abs_e_prev_,
                        &e2_prev_,
                        &w2_prev_,
                        &u_prev_,
                        &max_excess_,
                        &settle_candidate_,
                        &tail_max_,
                        &before_max_,
                        &t_prev_,
                        &last_t_,
                        &in_band_,
                        &have_sample_,
                        &have_u_,
                        &in_tail_})
    (*v)[l] = 0.0;
}

MetricsAccumulator::Progress LaneMetrics::progress(std::size_t l) const {
  MetricsAccumulator::Progress p;
  p.m.ise = ise_[l];
  p.m.iae = iae_[l];
  p.m.itae = itae_[l];
  p.m.ise_watched = ise_watched_[l];
  p.m.max_abs_watched = max_abs_watched_[l];
  p.m.final_abs_error = final_abs_error_[l];
  p.m.control_effort = control_effort_[l];
  p.m.max_abs_u = max_abs_u_[l];
  p.m.max_abs_u_commanded = max_abs_u_commanded_[l];
  p.m.total_variation_u = total_variation_u_[l];
  p.have_sample = have_sample_[l] != 0.0;
  p.t_prev = t_prev_[l];
  p.abs_e_prev = abs_e_prev_[l];
  p.e2_prev = e2_prev_[l];
  p.w2_prev = w2_prev_[l];
  p.have_u = have_u_[l] != 0.0;
  p.u_prev = u_prev_[l];
  p.max_excess = max_excess_[l];
  p.in_band = in_band_[l] != 0.0;
  p.settle_candidate = settle_candidate_[l];
  p.in_tail = in_tail_[l] != 0.0;
  p.tail_max = tail_max_[l];
  p.before_max = before_max_[l];
  p.last_t = last_t_[l];
  return p;
}

}  // namespace tuner::detail
