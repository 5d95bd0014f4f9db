#include "double_cartpole.hpp"

#include <numbers>

namespace tuner::double_cartpole {

namespace {
// Strictly positive physical quantities get this lower bound: zero would divide by zero.
constexpr double kTiny = 1e-9;
constexpr double kForever = plants::Pulse::kForever;
}  // namespace

const OptionTable<DoubleCartpoleTraits::Parameters>& DoubleCartpoleTraits::table() {
  using P = Parameters;
  static const OptionTable<P> t{{
      {"m0", &P::m0, kTiny, 1e4, "kg", "cart mass"},
      {"m1", &P::m1, kTiny, 1e4, "kg", "lower link mass (a uniform rod)"},
      {"m2", &P::m2, kTiny, 1e4, "kg", "upper link mass (a uniform rod)"},
      {"L1", &P::L1, kTiny, 1e3, "m", "lower link length"},
      {"L2", &P::L2, kTiny, 1e3, "m", "upper link length"},
      {"g", &P::g, 0.0, 1e3, "m/s^2", "gravitational acceleration"},
      {"b0", &P::b0, 0.0, 1e6, "N s/m", "viscous friction of the cart"},
      {"b1", &P::b1, 0.0, 1e6, "N m s/rad", "viscous friction of the cart-link joint"},
      {"b2", &P::b2, 0.0, 1e6, "N m s/rad", "viscous friction of the link-link joint"},
      {"F", &P::pulse, -1e6, 1e6, "N",
       "horizontal push at the upper link's tip, positive toward +x"},
      {"F_start", &P::pulse_start, 0.0, kForever, "s", "time the push starts"},
      {"F_duration", &P::pulse_duration, 0.0, kForever, "s",
       "how long the push lasts (1e300: constant from F_start)"},
      {"Fmax", &P::input_limit, 0.0, 1e6, "N", "cart force limit |Fc| <= Fmax (0: no limit)"},
      {"theta_fall", &P::terminal_limit, 1e-3, std::numbers::pi, "rad",
       "the pendulum has fallen at |theta1| >= this or |theta2| >= this"},
  }};
  return t;
}

PlantShape DoubleCartpoleTraits::shape() {
  PlantShape s;
  s.states = {{"x", "m", "cart position, positive toward +x"},
              {"x_dot", "m/s", "cart velocity"},
              {"theta1", "rad", "lower link angle from upright, positive leaning toward +x"},
              {"theta1_dot", "rad/s", "lower link angular rate"},
              {"theta2", "rad", "upper link angle from upright (absolute), positive toward +x"},
              {"theta2_dot", "rad/s", "upper link angular rate"}};
  s.input = {"Fc", "N", "horizontal force on the cart, positive toward +x"};
  s.input_limit_parameter = "Fmax";
  s.tracked_state = 0;
  s.terminal = TerminalCondition{2, "theta_fall", "fell"};
  // The upper link falls on its own too (theta1 near 0 with theta2 past the limit): a window.
  s.terminal_windows = {{4, "-theta_fall", "theta_fall", "upper link fell"}};
  s.operating_point = State(Model::kStates);
  s.operating_input = 0.0;
  s.scenarios = {
      plants::plant_scenario("push", "a 2 N push at the upper tip toward +x from t = 2 s for 0.1 s",
                             {{"F", 2.0}, {"F_start", 2.0}, {"F_duration", 0.1}})};
  return s;
}

}  // namespace tuner::double_cartpole
