#include "dc_motor.hpp"

namespace tuner::dc_motor {

namespace {
// Strictly positive physical quantities get this lower bound: zero would divide by zero.
constexpr double kTiny = 1e-9;
constexpr double kForever = plants::Pulse::kForever;
}  // namespace

const OptionTable<DcMotorTraits::Parameters>& DcMotorTraits::table() {
  using P = Parameters;
  static const OptionTable<P> t{{
      {"R", &P::R, kTiny, 1e6, "ohm", "armature resistance"},
      {"L", &P::L, kTiny, 1e3, "H", "armature inductance"},
      {"K", &P::K, 0.0, 1e3, "N m/A", "torque constant = back-EMF constant in V s/rad"},
      {"J", &P::J, kTiny, 1e4, "kg m^2", "inertia of the rotor and its load"},
      {"b", &P::b, 0.0, 1e4, "N m s/rad", "viscous friction"},
      {"T_load", &P::pulse, -1e6, 1e6, "N m", "load torque, opposing positive speed"},
      {"T_start", &P::pulse_start, 0.0, kForever, "s", "time the load torque starts"},
      {"T_duration", &P::pulse_duration, 0.0, kForever, "s",
       "how long the load torque lasts (1e300: constant from T_start)"},
      {"Vmax", &P::input_limit, 0.0, 1e6, "V", "armature voltage limit |Va| <= Vmax (0: no limit)"},
      {"I_trip", &P::terminal_limit, 1e-6, 1e6, "A",
       "the overcurrent protection trips at |i| >= this"},
  }};
  return t;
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

}  // namespace tuner::dc_motor
