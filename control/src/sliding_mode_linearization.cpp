#include "tuner/sliding_mode_linearization.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "tuner/error.hpp"
#include "tuner/format.hpp"

namespace tuner {

namespace {

std::size_t rate_index(std::size_t loop, const PositionTiltIndices& at) {
  return loop == kLoopX ? at.velocity : at.tilt_rate;
}

}  // namespace

ControllerLinearization sliding_mode_linearization(const IntegralSlidingModeOptions& o,
                                                   const Plant& model, double switching_weight) {
  const PlantShape& shape = model.shape();
  const State& s_op = shape.operating_point;
  const std::size_t n = s_op.size();
  // The reference held at the operating point: every error is 0 there.
  const Reference ref{s_op[o.indices.position], s_op[o.indices.velocity], 0.0};
  const AffineModel at_op = model.affine(s_op, shape.operating_input);

  std::array<double, kLoopCount> c{};     // c_q: the weight of z_q in Va
  std::array<double, kLoopCount> z_op{};  // z_q holding s_q = 0 at the operating point
  for (std::size_t q = 0; q < kLoopCount; ++q) {
    if (!o.enabled[q]) continue;
    const double b = at_op.b[rate_index(q, o.indices)];
    if (!(std::abs(b) >= o.min_input_gain) || !std::isfinite(b))
      throw RunError("integral sliding mode: the model's input gain at the operating point, " +
                     format_number(b) + ", is too close to 0 to linearize the law");
    c[q] = switching_weight * o.loops[q].k / (b * o.phi);
    const LoopError e = loop_error(q, s_op, ref, o.indices);
    z_op[q] = -(o.loops[q].lambda * e.error + e.error_rate);
  }

  // Va with z held, and zeta's rate, at a state s.
  const auto voltage = [&](const State& s) {
    const AffineModel affine = model.affine(s, shape.operating_input);
    double va = 0.0;
    for (std::size_t q = 0; q < kLoopCount; ++q) {
      if (!o.enabled[q]) continue;
      const std::size_t r = rate_index(q, o.indices);
      const SlidingLoopTerms t = sliding_loop_terms(
          o.loops[q], o.phi, loop_error(q, s, ref, o.indices), z_op[q], affine.f[r], affine.b[r]);
      va += t.equivalent + switching_weight * t.switching;
    }
    return va;
  };
  const auto zeta_rate = [&](const State& s) {
    double rate = 0.0;
    for (std::size_t q = 0; q < kLoopCount; ++q)
      if (o.enabled[q])
        rate += c[q] * integral_term_rate(o.loops[q], loop_error(q, s, ref, o.indices));
    return rate;
  };

  const bool switches = std::any_of(c.begin(), c.end(), [](double v) { return v != 0.0; });
  ControllerLinearization lin;
  lin.order = switches ? 1 : 0;
  lin.Dc.resize(n);
  if (switches) {
    lin.Ac = {0.0};
    lin.Cc = {1.0};
    lin.Bc.resize(n);
  }
  for (std::size_t j = 0; j < n; ++j) {
    const double h = 1e-6 * std::max(1.0, std::abs(s_op[j]));
    State plus = s_op, minus = s_op;
    plus[j] += h;
    minus[j] -= h;
    lin.Dc[j] = (voltage(plus) - voltage(minus)) / (2.0 * h);
    if (switches) lin.Bc[j] = (zeta_rate(plus) - zeta_rate(minus)) / (2.0 * h);
  }
  return lin;
}

}  // namespace tuner
