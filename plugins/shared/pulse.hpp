#pragma once
// A disturbance that acts with a constant value from a start time for a duration (or for ever),
// shared by the bundled plants that offer a push or a load step. Header only: this folder has no
// CMakeLists.txt, so it is no plugin of its own.
#include <cmath>

namespace tuner::plants {

struct Pulse {
  // A duration meaning "from start on, for ever".
  static constexpr double kForever = 1e300;
  // Times closer than this (s) count as equal at the edges, so that t_k = k*dt lands on the
  // intended side of start and start + duration despite rounding in k*dt.
  static constexpr double kTimeTolerance = 1e-9;

  double value = 0.0;
  double start = 0.0;
  double duration = kForever;

  // value while start <= t < start + duration, 0 otherwise.
  double at(double t) const {
    if (value == 0.0) return 0.0;
    const bool started = t >= start - kTimeTolerance;
    const bool ended = duration < kForever && t >= start + duration - kTimeTolerance;
    return started && !ended ? value : 0.0;
  }
};

}  // namespace tuner::plants
