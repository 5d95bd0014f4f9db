#include "lane_metrics.hpp"

#include <cmath>

#include "lane_vectors.hpp"

namespace tuner::detail {

LaneMetrics::LaneMetrics(const MetricsAccumulator& like)
    : step_metrics_(like.step_metrics()),
      step_target_(like.step_target()),
      step_sign_(like.step_sign()),
      band_(like.band()),
      tail_(like.tail()) {}

using namespace lane_vectors;

// One sample of every lane in GCC vector operations; compiled for AVX-512F, AVX2 and the
// baseline with -ffp-contract=off (core/CMakeLists.txt), so that every variant, and each lane,
// gives the scalar accumulator's bits (inline in tuner/metrics.hpp, whose order this follows).
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
__attribute__((target_clones("avx512f", "avx2", "default")))
#endif
void LaneMetrics::add(const LaneValues& t_in, double dt, const LaneValues& e_in,
                      const LaneValues& y_in, const LaneValues& w_in, const LaneValues& u_in,
                      const LaneValues& commanded) {
  const Lanes zero{}, one = zero + 1.0;
  const Lanes t = ld(t_in), t_prev = ld(t_prev_);
  const Lanes h = t - t_prev;
  const Lanes e = ld(e_in), w = ld(w_in), u = ld(u_in);
  st(max_abs_u_commanded_, max_of(ld(max_abs_u_commanded_), abs_of(ld(commanded))));
  const Lanes abs_e = abs_of(e);
  const Lanes e2 = e * e;
  const Lanes w2 = w * w;
  // The scalar accumulator adds no area at an episode's first sample. A lane's first sample is at
  // its t = 0 with t_prev reset to 0, so h is +0 and each area below is 0.5 * +0 * (a finite sum
  // of non-negative terms) = +0, which leaves the sum's bits: no select (no mask, which AVX-512F
  // alone cannot reuse in vector registers).
  st(ise_, ld(ise_) + 0.5 * h * (ld(e2_prev_) + e2));
  st(iae_, ld(iae_) + 0.5 * h * (ld(abs_e_prev_) + abs_e));
  st(itae_, ld(itae_) + 0.5 * h * (t_prev * ld(abs_e_prev_) + t * abs_e));
  st(ise_watched_, ld(ise_watched_) + 0.5 * h * (ld(w2_prev_) + w2));
  st(abs_e_prev_, abs_e);
  st(e2_prev_, e2);
  st(w2_prev_, w2);
  st(max_abs_watched_, max_of(ld(max_abs_watched_), abs_of(w)));
  st(final_abs_error_, abs_e);
  // Each lane at its own time: 1 or 0 for in the tail, and for in the window before it
  // (steady_periodic), each one ?: on one comparison; a maximum with |e| times 0 leaves a maximum
  // of non-negative values as it is.
  const Lanes in_tail = t >= zero + tail_.start ? one : zero;
  const Lanes before = (t >= zero + (2.0 * tail_.start - tail_.end) ? one : zero) - in_tail;
  st(tail_max_, max_of(ld(tail_max_), abs_e * in_tail));
  st(before_max_, max_of(ld(before_max_), abs_e * before));
  st(in_tail_, max_of(ld(in_tail_), in_tail));
  if (step_metrics_) {
    // in_band_ is 1 or 0 per lane, so a lane enters the band (and starts a settling candidate)
    // where the new value is the larger.
    const Lanes error_to_target = ld(y_in) - step_target_;
    const Lanes in_band = zero + band_ < abs_of(error_to_target) ? zero : one;
    st(settle_candidate_, ld(in_band_) < in_band ? t : ld(settle_candidate_));
    st(in_band_, in_band);
    st(max_excess_, max_of(ld(max_excess_), error_to_target * step_sign_));
  }
  st(control_effort_, ld(control_effort_) + u * u * dt);
  st(max_abs_u_, max_of(ld(max_abs_u_), abs_of(u)));
  // No variation at an episode's first input: have_u_ is 0 there, and 0 times a finite |du| adds
  // +0 (u is finite: a non-finite command ends the episode before it is sampled).
  st(total_variation_u_, ld(total_variation_u_) + ld(have_u_) * abs_of(u - ld(u_prev_)));
  st(u_prev_, u);
  st(have_sample_, one);
  st(have_u_, one);
  st(t_prev_, t);
  st(last_t_, t);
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
