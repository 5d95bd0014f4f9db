#include "double_cartpole.hpp"

#include <numbers>

namespace tuner::double_cartpole {

namespace {
// Strictly positive physical quantities get this lower bound: zero would divide by zero.
constexpr double kTiny = 1e-9;
constexpr double kForever = plants::Pulse::kForever;

// The parameters' order in DoubleCartpoleTraits::parameters().
enum Index { m0, m1, m2, L1, L2, g, b0, b1, b2, F, F_start, F_duration, Fmax, theta_fall };
}  // namespace

ParameterList DoubleCartpoleTraits::parameters() {
  const DoubleCartpoleConstants d;
  return {
      {"m0", d.m0, kTiny, 1e4, "kg", "cart mass"},
      {"m1", d.m1, kTiny, 1e4, "kg", "lower link mass (a uniform rod)"},
      {"m2", d.m2, kTiny, 1e4, "kg", "upper link mass (a uniform rod)"},
      {"L1", d.L1, kTiny, 1e3, "m", "lower link length"},
      {"L2", d.L2, kTiny, 1e3, "m", "upper link length"},
      {"g", d.g, 0.0, 1e3, "m/s^2", "gravitational acceleration"},
      {"b0", d.b0, 0.0, 1e6, "N s/m", "viscous friction of the cart"},
      {"b1", d.b1, 0.0, 1e6, "N m s/rad", "viscous friction of the cart-link joint"},
      {"b2", d.b2, 0.0, 1e6, "N m s/rad", "viscous friction of the link-link joint"},
      {"F", 0.0, -1e6, 1e6, "N", "horizontal push at the upper link's tip, positive toward +x"},
      {"F_start", 0.0, 0.0, kForever, "s", "time the push starts"},
      {"F_duration", kForever, 0.0, kForever, "s",
       "how long the push lasts (1e300: constant from F_start)"},
      {"Fmax", 0.0, 0.0, 1e6, "N", "cart force limit |Fc| <= Fmax (0: no limit)"},
      {"theta_fall", 0.5, 1e-3, std::numbers::pi, "rad",
       "the pendulum has fallen at |theta1| >= this"},
  };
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
  s.operating_point = State(Model::kStates);
  s.operating_input = 0.0;
  s.scenarios = {
      plants::plant_scenario("push", "a 2 N push at the upper tip toward +x from t = 2 s for 0.1 s",
                             {{"F", 2.0}, {"F_start", 2.0}, {"F_duration", 0.1}})};
  return s;
}

DoubleCartpoleModel DoubleCartpoleTraits::model(std::span<const double> v) {
  return DoubleCartpoleModel(
      DoubleCartpoleConstants{v[m0], v[m1], v[m2], v[L1], v[L2], v[g], v[b0], v[b1], v[b2]});
}

plants::Pulse DoubleCartpoleTraits::disturbance(std::span<const double> v) {
  return {v[F], v[F_start], v[F_duration]};
}

double DoubleCartpoleTraits::input_limit(std::span<const double> v) { return v[Fmax]; }

}  // namespace tuner::double_cartpole
