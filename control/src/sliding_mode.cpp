#include "tuner/sliding_mode.hpp"

#include <algorithm>
#include <cmath>

#include "tuner/error.hpp"
#include "tuner/format.hpp"

namespace tuner {

namespace {
const char* loop_name(std::size_t loop) { return loop == kLoopX ? "x" : "theta"; }
}  // namespace

bool IntegralSlidingModeOptions::is_valid(std::string* error) const {
  auto fail = [&](const std::string& why) {
    if (error) *error = why;
    return false;
  };
  for (std::size_t q = 0; q < kLoopCount; ++q) {
    const SlidingLoopGains& g = loops[q];
    if (!std::isfinite(g.lambda) || !std::isfinite(g.k) || !std::isfinite(g.l1) ||
        !std::isfinite(g.l2))
      return fail(std::string("the gains of the ") + loop_name(q) + " loop must be finite");
  }
  if (!(phi > 0.0) || !std::isfinite(phi))
    return fail("phi = " + format_number(phi) + ": the boundary layer must be > 0");
  if (!(dt > 0.0) || !std::isfinite(dt))
    return fail("dt = " + format_number(dt) + ": the control period must be > 0");
  if (!(min_input_gain >= 0.0) || !std::isfinite(min_input_gain))
    return fail("min_input_gain = " + format_number(min_input_gain) + " must be >= 0");
  if (!enabled[kLoopX] && !enabled[kLoopTheta]) return fail("no loop is enabled");
  return true;
}

double saturate(double v) { return std::clamp(v, -1.0, 1.0); }

std::size_t loop_rate_index(std::size_t loop, const PositionTiltIndices& at) {
  return loop == kLoopX ? at.velocity : at.tilt_rate;
}

LoopError loop_error(std::size_t loop, const State& s, const Reference& ref,
                     const PositionTiltIndices& at) {
  if (loop == kLoopX)
    return {ref.value - s[at.position], ref.rate - s[at.velocity], ref.acceleration};
  return {0.0 - s[at.tilt], 0.0 - s[at.tilt_rate], 0.0};
}

SlidingLoopTerms sliding_loop_terms(const SlidingLoopGains& gains, double phi, const LoopError& e,
                                    double z, double drift, double input_gain) {
  SlidingLoopTerms t;
  t.error = e.error;
  t.error_rate = e.error_rate;
  t.s0 = gains.lambda * e.error + e.error_rate;
  t.z = z;
  t.s = t.s0 + z;
  t.drift = drift;
  t.input_gain = input_gain;
  // With Va = equivalent alone, q_dd = f + b Va = q_d_ddot + l1 e + l2 e_dot, so e follows
  // Eq. 26; the switching term then gives s_dot = -k sat(s/phi) (docs/controllers.md).
  t.equivalent =
      (e.desired_acceleration - drift + gains.l1 * e.error + gains.l2 * e.error_rate) / input_gain;
  t.switching = gains.k / input_gain * saturate(t.s / phi);
  return t;
}

double integral_term_rate(const SlidingLoopGains& gains, const LoopError& e) {
  return -gains.lambda * e.error_rate + gains.l1 * e.error + gains.l2 * e.error_rate;
}

IntegralSlidingMode::IntegralSlidingMode(const IntegralSlidingModeOptions& options)
    : options_(options) {
  std::string why;
  if (!options_.is_valid(&why)) throw UsageError("integral sliding mode: " + why);
  for (std::size_t q = 0; q < kLoopCount; ++q) {
    const SlidingLoopGains& g = options_.loops[q];
    z_rate_gain_[q] = g.l2 - g.lambda;
    z_euler_gain_[q] = options_.dt * g.l1;
  }
}

// update()'s body, inlined into both of its entry points so that update_ismc_voltage() returns
// the voltage it summed in a register.
[[gnu::always_inline]] inline double IntegralSlidingMode::step_terms(const State& s,
                                                                     const Reference& ref,
                                                                     const AffineModel& model) {
  double va = 0.0;
  for (std::size_t q = 0; q < kLoopCount; ++q) {
    if (!options_.enabled[q]) continue;
    const std::size_t rate = loop_rate_index(q, options_.indices);
    const double b = model.b[rate];
    if (!(std::abs(b) >= options_.min_input_gain) || !std::isfinite(b))
      throw RunError(std::string("integral sliding mode: the model's input gain b_") +
                     loop_name(q) + " = " + format_number(b) + " is too close to 0 (|b| < " +
                     format_number(options_.min_input_gain) +
                     ") at x = " + format_number(s[options_.indices.position]) +
                     ", theta = " + format_number(s[options_.indices.tilt]));
    const SlidingLoopGains& g = options_.loops[q];
    const LoopError e = loop_error(q, s, ref, options_.indices);
    if (!started_) {
      z_[q] = -(g.lambda * e.error + e.error_rate);
    } else {
      // Exact for the e_dot terms, forward Euler for l1 e (see the header).
      z_[q] +=
          z_rate_gain_[q] * (e.error - previous_error_[q]) + z_euler_gain_[q] * previous_error_[q];
    }
    previous_error_[q] = e.error;
    terms_[q] = sliding_loop_terms(g, options_.phi, e, z_[q], model.f[rate], b);
    va += terms_[q].equivalent + terms_[q].switching;
  }
  ismc_voltage_ = va;
  started_ = true;
  return va;
}

const SlidingTerms& IntegralSlidingMode::update(const State& s, const Reference& ref,
                                                const AffineModel& model) {
  step_terms(s, ref, model);
  return terms_;
}

double IntegralSlidingMode::update_ismc_voltage(const State& s, const Reference& ref,
                                                const AffineModel& model) {
  return step_terms(s, ref, model);
}

ParameterList sliding_mode_parameters() {
  // Search boxes: signed for k, l1, l2 (with all of them positive the linearized summed law is
  // unstable for every sampled vector; docs/controllers.md). Their extent comes from the wide-box
  // study of docs/controllers.md (tools/box_study): the ISE-best gains found in boxes 30-300 times
  // wider than these lie inside with margin. lambda cancels out of s, so its box only matters for
  // the split of s between s0 and z.
  // Defaults: found by `stability_study --k-limit 50 --l-limit 10 --find-defaults 1000000`
  // (the best step ISE among the linearly stable vectors that stay up on the step and the sine),
  // rounded; lambda set to 1 since it changes nothing.
  return {
      {"lambda_x", 1.0, -20.0, 20.0, "1/s", "slope of s0_x = lambda_x e_x + e_x_dot (cancels in s)",
       ParameterScale::linear, /*cancels_out=*/true},
      {"lambda_theta", 1.0, -20.0, 20.0, "1/s", "slope of s0_theta (cancels in s)",
       ParameterScale::linear, /*cancels_out=*/true},
      {"k_x", 0.77, -100.0, 100.0, "m/s^2", "switching gain of the x loop"},
      {"k_theta", 36.4, -500.0, 500.0, "rad/s^2", "switching gain of the theta loop"},
      {"l1_x", -8.9, -500.0, 150.0, "1/s^2", "x error dynamics e_dd = -l1 e - l2 e_dot: l1"},
      {"l2_x", -9.4, -400.0, 150.0, "1/s", "x error dynamics: l2"},
      {"l1_theta", 3.5, -2000.0, 5000.0, "1/s^2", "theta error dynamics: l1"},
      {"l2_theta", 1.9, -300.0, 800.0, "1/s", "theta error dynamics: l2"},
      {"phi", 0.98, 1e-3, 100.0, "", "boundary layer of sat(s/phi), > 0", ParameterScale::log},
  };
}

PositionTiltIndices position_tilt_indices(const ControllerSetup& setup,
                                          const std::string& controller) {
  const PlantShape* shape = plant_shape(setup);
  if (shape == nullptr || !shape->position_tilt)
    throw UsageError(controller +
                     ": needs a position-and-tilt plant (one whose shape declares position_tilt)");
  return *shape->position_tilt;
}

IntegralSlidingModeOptions sliding_mode_options(std::span<const double> values, double dt,
                                                const PositionTiltIndices& indices) {
  if (values.size() < kSlidingModeParameterCount)
    throw UsageError("integral sliding mode: expected at least " +
                     std::to_string(kSlidingModeParameterCount) + " values, got " +
                     std::to_string(values.size()));
  IntegralSlidingModeOptions o;
  o.loops[kLoopX] = {values[0], values[2], values[4], values[5]};
  o.loops[kLoopTheta] = {values[1], values[3], values[6], values[7]};
  o.phi = values[8];
  o.dt = dt;
  for (std::size_t q = 0; q < kLoopCount; ++q) {
    const SlidingLoopGains& g = o.loops[q];
    o.enabled[q] = !(g.k == 0.0 && g.l1 == 0.0 && g.l2 == 0.0);
  }
  o.indices = indices;
  std::string why;
  if (!o.is_valid(&why)) throw UsageError("integral sliding mode: " + why);
  return o;
}

void require_position_tilt(const PlantShape& shape, const std::string& who) {
  if (shape.position_tilt) return;
  std::string states;
  for (const Quantity& q : shape.states) states += (states.empty() ? "" : ", ") + q.name;
  throw UsageError(who +
                   " needs a position-and-tilt plant (a cart-and-pendulum structure: position, "
                   "velocity, tilt, tilt rate); this plant's states are " +
                   states);
}

}  // namespace tuner
