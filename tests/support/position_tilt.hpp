#pragma once
// The four-state position-and-tilt layout the test doubles and the twsb tests share: where x,
// x_dot, theta and theta_dot sit, and a shape declaring them (a fall at |theta| >= theta_fall).
#include <cstddef>

#include "tuner/plant.hpp"

namespace tuner {

inline constexpr std::size_t kX = 0;
inline constexpr std::size_t kXDot = 1;
inline constexpr std::size_t kTheta = 2;
inline constexpr std::size_t kThetaDot = 3;

namespace testing {

inline PlantShape position_tilt_shape() {
  PlantShape s;
  s.states = {{"x", "m", "position"},
              {"x_dot", "m/s", "velocity"},
              {"theta", "rad", "tilt"},
              {"theta_dot", "rad/s", "tilt rate"}};
  s.input = {"Va", "V", "input"};
  s.tracked_state = kX;
  s.terminal = TerminalCondition{kTheta, "theta_fall", "fell"};
  s.position_tilt = PositionTiltIndices{kX, kXDot, kTheta, kThetaDot};
  s.operating_point = State(4);
  return s;
}

// The shape above, one object for the test doubles' shape() to return.
inline const PlantShape& shared_position_tilt_shape() {
  static const PlantShape shape = position_tilt_shape();
  return shape;
}

}  // namespace testing
}  // namespace tuner
