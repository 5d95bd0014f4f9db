#pragma once
// The equations of the maglev plant (docs/plant.md), free of the engine's types so that the
// plugin and its tests share one copy.
//
// State s = [z, z_dot, i]: the gap below the magnet (m, positive down), its rate (m/s), the coil
// current (A). Input V (V) across the coil; disturbance: a vertical force on the ball (N,
// positive down).
#include <cmath>
#include <cstddef>

namespace tuner::maglev {

// The constants the equations use (the plugin's parameters, minus the scenario ones).
struct MaglevConstants {
  double m = 0.02;      // ball mass (kg)
  double g = 9.81;      // gravitational acceleration (m/s^2)
  double L = 0.5;       // coil inductance (H)
  double R = 10.0;      // coil resistance (ohm)
  double k = 1.962e-5;  // magnet constant: force k i^2 / z^2 (N m^2/A^2)
};

struct MaglevModel {
  static constexpr std::size_t kStates = 3;

  MaglevConstants c;

  //   m z_dd  = m g - k i^2 / z^2 + F
  //   L di/dt = V - R i
  void rates(const double* s, double v, double force, double* ds) const {
    const double z = s[0], z_dot = s[1], i = s[2];
    ds[0] = z_dot;
    ds[1] = c.g - c.k * i * i / (c.m * z * z) + force / c.m;
    ds[2] = (v - c.R * i) / c.L;
  }

  // d(ds)/dV: the derivative is affine in the voltage.
  void input_rates(const double*, double* b) const {
    b[0] = 0.0;
    b[1] = 0.0;
    b[2] = 1.0 / c.L;
  }

  // The current that holds the ball at gap z (magnet force = weight): i = z sqrt(m g / k).
  double holding_current(double z) const { return z * std::sqrt(c.m * c.g / c.k); }

  // The ball's energy, kinetic plus gravity's potential (z down) (J): it changes only by the
  // magnet's and the disturbance's work, (F - k i^2 / z^2) z_dot per second.
  double mechanical_energy(const double* s) const {
    return 0.5 * c.m * s[1] * s[1] - c.m * c.g * s[0];
  }
  // The coil's stored energy (J): it changes by V i - R i^2 per second. The model's inductance is
  // constant (the equations), so no motional EMF couples the two balances.
  double coil_energy(const double* s) const { return 0.5 * c.L * s[2] * s[2]; }
};

}  // namespace tuner::maglev
