#pragma once
// The state of a position-and-tilt plant and the reference it tracks.
#include <array>
#include <cstddef>

namespace tuner {

// s = [x, x_dot, theta, theta_dot] (conventions: docs/plant.md).
using State = std::array<double, 4>;
inline constexpr std::size_t kX = 0;
inline constexpr std::size_t kXDot = 1;
inline constexpr std::size_t kTheta = 2;
inline constexpr std::size_t kThetaDot = 3;

// Desired position and its derivatives at one time; the desired tilt is always 0.
struct Reference {
  double x = 0.0;
  double x_dot = 0.0;
  double x_ddot = 0.0;
};

// Accelerations [x_dd, theta_dd] = f + b * voltage.
struct AffineModel {
  std::array<double, 2> f{};
  std::array<double, 2> b{};
};

}  // namespace tuner
