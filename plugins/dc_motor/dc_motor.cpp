#include "dc_motor.hpp"

namespace tuner::dc_motor {

namespace {
// Strictly positive physical quantities get this lower bound: zero would divide by zero.
constexpr double kTiny = 1e-9;
constexpr double kForever = plants::Pulse::kForever;

// The parameters' order in DcMotorTraits::parameters().
enum Index { R, L, K, J, b, T_load, T_start, T_duration, Vmax, I_trip };
}  // namespace

ParameterList DcMotorTraits::parameters() {
  const MotorConstants d;
  return {
      {"R", d.R, kTiny, 1e6, "ohm", "armature resistance"},
      {"L", d.L, kTiny, 1e3, "H", "armature inductance"},
      {"K", d.K, 0.0, 1e3, "N m/A", "torque constant = back-EMF constant in V s/rad"},
      {"J", d.J, kTiny, 1e4, "kg m^2", "inertia of the rotor and its load"},
      {"b", d.b, 0.0, 1e4, "N m s/rad", "viscous friction"},
      {"T_load", 0.0, -1e6, 1e6, "N m", "load torque, opposing positive speed"},
      {"T_start", 0.0, 0.0, kForever, "s", "time the load torque starts"},
      {"T_duration", kForever, 0.0, kForever, "s",
       "how long the load torque lasts (1e300: constant from T_start)"},
      {"Vmax", 24.0, 0.0, 1e6, "V", "armature voltage limit |Va| <= Vmax (0: no limit)"},
      {"I_trip", 20.0, 1e-6, 1e6, "A", "the overcurrent protection trips at |i| >= this"},
  };
}

PlantShape DcMotorTraits::shape() {
  PlantShape s;
  s.states = {{"theta", "rad", "shaft angle"},
              {"omega", "rad/s", "shaft speed"},
              {"i", "A", "armature current"}};
  s.input = {"Va", "V", "armature voltage, positive driving toward +theta"};
  s.input_limit_parameter = "Vmax";
  s.tracked_state = 0;
  s.terminal = TerminalCondition{2, "I_trip", "tripped"};
  s.operating_point = State(Model::kStates);
  s.operating_input = 0.0;
  s.scenarios = {plants::plant_scenario(
      "load", "a 0.1 N m load torque from t = 2 s on (a twelfth of the stall torque)",
      {{"T_load", 0.1}, {"T_start", 2.0}, {"T_duration", kForever}})};
  return s;
}

DcMotorModel DcMotorTraits::model(std::span<const double> v) {
  return DcMotorModel{MotorConstants{v[R], v[L], v[K], v[J], v[b]}};
}

plants::Pulse DcMotorTraits::disturbance(std::span<const double> v) {
  return {v[T_load], v[T_start], v[T_duration]};
}

double DcMotorTraits::input_limit(std::span<const double> v) { return v[Vmax]; }

}  // namespace tuner::dc_motor
