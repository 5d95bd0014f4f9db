#include "adaline_lanes.hpp"

#include <cmath>

namespace tuner::mismc {

void AdalineLanes::set_lane(std::size_t lane, const AdalineOptions& options) {
  for (Loop& loop : loops_)
    for (std::size_t i = 0; i < 2; ++i) loop.w[i][lane] = options.initial_weights[i];
  learning_rate_[lane] = options.learning_rate;
  weight_limit_[lane] = options.weight_limit;
}

namespace {

// std::clamp(v, -limit, limit), the same comparisons in the same order (a NaN v stays NaN).
inline double clamp_weight(double v, double limit) {
  const double low = -limit;
  return v < low ? low : (limit < v ? limit : v);
}

// x - x is 0 exactly when x is finite (NaN for an infinity or a NaN): std::isfinite as
// arithmetic, so that the loops below vectorize.
inline bool finite(double x) { return x - x == 0.0; }

}  // namespace

// Plain loops over the lanes, which GCC vectorizes; compiled for AVX-512F, AVX2 and the baseline
// with -ffp-contract=off (CMakeLists.txt) so that every variant gives the scalar controller's bits.
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
__attribute__((target_clones("avx512f", "avx2", "default")))
#endif
void AdalineLanes::voltage(const IntegralSlidingModeLanes& law, LaneValues& va) {
  for (std::size_t l = 0; l < kLaneWidth; ++l) va[l] = 0.0;
  for (std::size_t q = 0; q < kLoopCount; ++q) {
    const IntegralSlidingModeLanes::LoopTerms& t = law.terms()[q];
    const LaneValues& enabled = law.enabled(q);
    Loop& loop = loops_[q];
    for (std::size_t l = 0; l < kLaneWidth; ++l) {
      const bool on = enabled[l] != 0.0;
      const double input = t.switching[l];
      const double w0 = loop.w[0][l], w1 = loop.w[1][l];
      const double y = w0 * input + w1;  // Adaline::output
      va[l] = on ? va[l] + (t.equivalent[l] + y) : va[l];
      // Adaline::learn with the error s_q / b_q (MismcController::update says why).
      const double error = t.s[l] / t.input_gain[l];
      const double step = learning_rate_[l] * error;
      const bool learns = on && finite(input) && finite(error);
      loop.w[0][l] = learns ? clamp_weight(w0 + step * input, weight_limit_[l]) : w0;
      loop.w[1][l] = learns ? clamp_weight(w1 + step, weight_limit_[l]) : w1;
    }
  }
}

}  // namespace tuner::mismc
