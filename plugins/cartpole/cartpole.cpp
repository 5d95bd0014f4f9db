#include "cartpole.hpp"

#include <numbers>

namespace tuner::cartpole {

namespace {
// Strictly positive physical quantities get this lower bound: zero would divide by zero.
constexpr double kTiny = 1e-9;
constexpr double kForever = plants::Pulse::kForever;
}  // namespace

const OptionTable<CartpoleTraits::Parameters>& CartpoleTraits::table() {
  using P = Parameters;
  static const OptionTable<P> t{{
      {"M", &P::M, kTiny, 1e4, "kg", "cart mass"},
      {"m", &P::m, kTiny, 1e4, "kg", "pole mass (a uniform rod)"},
      {"l", &P::l, kTiny, 1e3, "m", "pivot to the pole's centre of mass (half the pole's length)"},
      {"g", &P::g, 0.0, 1e3, "m/s^2", "gravitational acceleration"},
      {"K", &P::K, 0.0, 1e3, "N m/A", "motor torque constant = back-EMF constant in V s/rad"},
      {"R", &P::R, kTiny, 1e6, "ohm", "motor resistance"},
      {"r", &P::r, kTiny, 1e3, "m", "radius of the motor's pulley that pulls the belt"},
      {"Jm", &P::Jm, 0.0, 1e3, "kg m^2", "motor and pulley inertia"},
      {"bc", &P::bc, 0.0, 1e6, "N s/m", "viscous friction of the cart"},
      {"bp", &P::bp, 0.0, 1e6, "N m s/rad", "viscous friction of the pivot"},
      {"F", &P::pulse, -1e6, 1e6, "N", "horizontal push at the pole's tip, positive toward +x"},
      {"F_start", &P::pulse_start, 0.0, kForever, "s", "time the push starts"},
      {"F_duration", &P::pulse_duration, 0.0, kForever, "s",
       "how long the push lasts (1e300: constant from F_start)"},
      {"Vmax", &P::input_limit, 0.0, 1e6, "V", "motor voltage limit |Va| <= Vmax (0: no limit)"},
      {"theta_fall", &P::terminal_limit, 1e-3, std::numbers::pi, "rad",
       "the pole has fallen at |theta| >= this"},
  }};
  return t;
}

PlantShape CartpoleTraits::shape() {
  PlantShape s;
  s.states = {{"x", "m", "cart position, positive toward +x"},
              {"x_dot", "m/s", "cart velocity"},
              {"theta", "rad", "pole angle from upright, positive leaning toward +x"},
              {"theta_dot", "rad/s", "pole angular rate"}};
  s.input = {"Va", "V", "motor voltage, positive driving the cart toward +x"};
  s.input_limit_parameter = "Vmax";
  s.tracked_state = 0;
  s.terminal = TerminalCondition{2, "theta_fall", "fell"};
  s.position_tilt = PositionTiltIndices{0, 1, 2, 3};
  s.operating_point = State(Model::kStates);
  s.operating_input = 0.0;
  s.scenarios = {plants::plant_scenario(
      "push", "a 2 N push at the pole's tip toward +x from t = 2 s for 0.1 s",
      {{"F", 2.0}, {"F_start", 2.0}, {"F_duration", 0.1}})};
  return s;
}

}  // namespace tuner::cartpole
