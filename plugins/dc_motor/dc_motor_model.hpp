#pragma once
// The equations of the dc-motor plant (docs/plant.md), free of the engine's types so that the
// plugin, its tests and its probe share one copy.
//
// State s = [theta, omega, i]: shaft angle (rad), shaft speed (rad/s), armature current (A).
// Input Va (V) across the armature; disturbance: a load torque T_load (N m) opposing +omega.
namespace tuner::dc_motor {

inline constexpr int kStates = 3;

// The electromechanical constants the equations use (the plugin's parameters, minus the
// scenario ones: limits, trip current, load pulse).
struct MotorConstants {
  double R = 2.0;   // armature resistance (ohm)
  double L = 5e-3;  // armature inductance (H)
  double K = 0.1;   // torque constant = back-EMF constant (N m/A = V s/rad)
  double J = 5e-4;  // rotor and load inertia (kg m^2)
  double b = 1e-4;  // viscous friction (N m s/rad)
};

//   theta' = omega
//   J omega' = K i - b omega - T_load
//   L i'     = Va - R i - K omega
inline void motor_rates(const MotorConstants& c, const double* s, double va, double load,
                        double* ds) {
  const double omega = s[1], i = s[2];
  ds[0] = omega;
  ds[1] = (c.K * i - c.b * omega - load) / c.J;
  ds[2] = (va - c.R * i - c.K * omega) / c.L;
}

// Stored energy: rotor kinetic energy plus the inductance's magnetic energy (J).
inline double motor_energy(const MotorConstants& c, const double* s) {
  return 0.5 * c.J * s[1] * s[1] + 0.5 * c.L * s[2] * s[2];
}

// Power lost to resistance and friction (W): with the load torque's power, what the source's
// Va*i does not store.
inline double motor_dissipation(const MotorConstants& c, const double* s) {
  return c.R * s[2] * s[2] + c.b * s[1] * s[1];
}

}  // namespace tuner::dc_motor
