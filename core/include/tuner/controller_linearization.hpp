#pragma once
// A controller's linearization at the plant's operating point (PlantShape::operating_point and
// operating_input), with the reference held there: what the engine closes the loop with to
// report the spectral abscissa and the stability margins (docs/controllers.md, "Stability
// margins"). Plain vectors, no Eigen: plugins compile against this header.
//
// With dx = s - operating_point and du = u - operating_input, a controller of order m >= 0 is
//     dz/dt = Ac z + Bc dx,    du = Cc z + Dc dx
// Ac is m x m, Bc m x n, Cc 1 x m and Dc 1 x n (n: the plant's state size), row-major. A static
// law (m = 0) is du = Dc dx: the state-feedback law u = u0 - K (s - s_ref) has Dc = -K.
#include <cstddef>
#include <vector>

#include "tuner/state.hpp"

namespace tuner {

struct ControllerLinearization {
  std::size_t order = 0;  // m: the controller's own states
  std::vector<double> Ac;
  std::vector<double> Bc;
  std::vector<double> Cc;
  std::vector<double> Dc;

  // u = u0 - K (s - s_ref): order 0, Dc = -K.
  static ControllerLinearization static_gain(const State& K) {
    ControllerLinearization lin;
    lin.Dc.resize(K.size());
    for (std::size_t i = 0; i < K.size(); ++i) lin.Dc[i] = -K[i];
    return lin;
  }
};

}  // namespace tuner
