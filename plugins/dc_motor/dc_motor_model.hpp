#pragma once
// The equations of the dc-motor plant (docs/plant.md), free of the engine's types so that the
// plugin, its tests and its probe share one copy.
//
// State s = [theta, omega, i]: shaft angle (rad), shaft speed (rad/s), armature current (A).
// Input Va (V) across the armature; disturbance: a load torque T_load (N m) opposing +omega.
#include <cstddef>

namespace tuner::dc_motor {

// The electromechanical constants the equations use (the plugin's parameters, minus the
// scenario ones: limit, trip current, load pulse).
struct MotorConstants {
  double R = 2.0;   // armature resistance (ohm)
  double L = 5e-3;  // armature inductance (H)
  double K = 0.1;   // torque constant = back-EMF constant (N m/A = V s/rad)
  double J = 5e-4;  // rotor and load inertia (kg m^2)
  double b = 1e-4;  // viscous friction (N m s/rad)
};

struct DcMotorModel {
  static constexpr std::size_t kStates = 3;

  MotorConstants c;

  //   theta' = omega
  //   J omega' = K i - b omega - T_load
  //   L i'     = Va - R i - K omega
  void rates(const double* s, double va, double load, double* ds) const {
    const double omega = s[1], i = s[2];
    ds[0] = omega;
    ds[1] = (c.K * i - c.b * omega - load) / c.J;
    ds[2] = (va - c.R * i - c.K * omega) / c.L;
  }

  // d(ds)/dVa: the derivative is affine in the voltage, ds = rates(va = 0) + input_rates * va.
  void input_rates(const double*, double* b) const {
    b[0] = 0.0;
    b[1] = 0.0;
    b[2] = 1.0 / c.L;
  }

  // Stored energy: rotor kinetic energy plus the inductance's magnetic energy (J).
  double energy(const double* s) const { return 0.5 * c.J * s[1] * s[1] + 0.5 * c.L * s[2] * s[2]; }

  // Power lost to resistance and friction (W): with the load torque's power, what the source's
  // Va*i does not store.
  double dissipation(const double* s) const { return c.R * s[2] * s[2] + c.b * s[1] * s[1]; }
};

}  // namespace tuner::dc_motor
