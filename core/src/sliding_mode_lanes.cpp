#include "tuner/sliding_mode_lanes.hpp"

#include <algorithm>
#include <cmath>

#include "tuner/error.hpp"

namespace tuner {

IntegralSlidingModeLanes::IntegralSlidingModeLanes(const IntegralSlidingModeOptions& options)
    : options_(options) {
  std::string why;
  if (!options_.IsValid(&why)) throw UsageError("integral sliding mode: " + why);
  for (std::size_t l = 0; l < kLaneWidth; ++l) set_lane(l, options_);
}

void IntegralSlidingModeLanes::set_lane(std::size_t lane, const IntegralSlidingModeOptions& o) {
  for (std::size_t q = 0; q < kLoopCount; ++q) {
    const SlidingLoopGains& g = o.loops[q];
    Loop& loop = loops_[q];
    loop.lambda[lane] = g.lambda;
    loop.k[lane] = g.k;
    loop.l1[lane] = g.l1;
    loop.l2[lane] = g.l2;
    // The products IntegralSlidingMode makes once, with the constructor's dt.
    loop.z_rate_gain[lane] = g.l2 - g.lambda;
    loop.z_euler_gain[lane] = options_.dt * g.l1;
    loop.enabled[lane] = o.enabled[q];
  }
  phi_[lane] = o.phi;
}

void IntegralSlidingModeLanes::ismc_voltage(const LaneState& s, const Reference& ref,
                                            const LaneAffineModel& model, const LaneMask& active,
                                            LaneValues& va) {
  const PositionTiltIndices& at = options_.indices;
  for (std::size_t l = 0; l < kLaneWidth; ++l) va[l] = 0.0;
  for (std::size_t q = 0; q < kLoopCount; ++q) {
    Loop& loop = loops_[q];
    const bool x_loop = q == kLoopX;
    const LaneValues& position = s[x_loop ? at.position : at.tilt];
    const std::size_t rate_index = x_loop ? at.velocity : at.tilt_rate;
    const LaneValues& rate = s[rate_index];
    const LaneValues& f = model.f[rate_index];
    const LaneValues& b = model.b[rate_index];
    // loop_error(): the x loop tracks the reference, the theta loop holds 0.
    const double target = x_loop ? ref.value : 0.0;
    const double target_rate = x_loop ? ref.rate : 0.0;
    const double desired_acceleration = x_loop ? ref.acceleration : 0.0;
    for (std::size_t l = 0; l < kLaneWidth; ++l)
      if (active[l] && loop.enabled[l] &&
          (!(std::abs(b[l]) >= options_.min_input_gain) || !std::isfinite(b[l])))
        throw RunError("integral sliding mode: the model's input gain is too close to 0");
    for (std::size_t l = 0; l < kLaneWidth; ++l) {
      const double e = target - position[l];
      const double e_dot = target_rate - rate[l];
      if (!started_)
        loop.z[l] = -(loop.lambda[l] * e + e_dot);
      else
        loop.z[l] += loop.z_rate_gain[l] * (e - loop.previous_error[l]) +
                     loop.z_euler_gain[l] * loop.previous_error[l];
      loop.previous_error[l] = e;
      // sliding_loop_terms(), operation for operation.
      const double sliding = loop.lambda[l] * e + e_dot + loop.z[l];
      const double equivalent =
          (desired_acceleration - f[l] + loop.l1[l] * e + loop.l2[l] * e_dot) / b[l];
      const double switching = loop.k[l] / b[l] * std::clamp(sliding / phi_[l], -1.0, 1.0);
      va[l] = loop.enabled[l] ? va[l] + (equivalent + switching) : va[l];
    }
  }
  started_ = true;
}

}  // namespace tuner
