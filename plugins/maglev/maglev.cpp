#include "maglev.hpp"

namespace tuner::maglev {

namespace {
// Strictly positive physical quantities get this lower bound: zero would divide by zero.
constexpr double kTiny = 1e-9;
constexpr double kForever = plants::Pulse::kForever;
}  // namespace

const OptionTable<MaglevTraits::Parameters>& MaglevTraits::table() {
  using P = Parameters;
  static const OptionTable<P> t{{
      {"m", &P::m, kTiny, 1e3, "kg", "ball mass"},
      {"g", &P::g, 0.0, 1e3, "m/s^2", "gravitational acceleration"},
      {"L", &P::L, kTiny, 1e3, "H", "coil inductance"},
      {"R", &P::R, kTiny, 1e6, "ohm", "coil resistance"},
      {"k", &P::k, kTiny, 1.0, "N m^2/A^2", "magnet constant: the force on the ball is k i^2/z^2"},
      {"F", &P::pulse, -1e3, 1e3, "N", "vertical force on the ball, positive down"},
      {"F_start", &P::pulse_start, 0.0, kForever, "s", "time the force starts"},
      {"F_duration", &P::pulse_duration, 0.0, kForever, "s",
       "how long the force lasts (1e300: constant from F_start)"},
      {"Vmax", &P::input_limit, 0.0, 1e6, "V", "coil voltage limit |V| <= Vmax (0: no limit)"},
      {"z_min", &P::z_min, 0.0, 1.0, "m", "the ball hits the magnet at z <= this"},
      {"z_max", &P::z_max, 0.0, 10.0, "m", "the ball drops out of the field at z >= this"},
  }};
  return t;
}

PlantShape MaglevTraits::shape() {
  PlantShape s;
  s.states = {{"z", "m", "gap between magnet and ball, positive down"},
              {"z_dot", "m/s", "rate of the gap"},
              {"i", "A", "coil current"}};
  s.input = {"u", "V", "coil voltage"};
  s.input_limit_parameter = "Vmax";
  s.tracked_state = 0;
  // z0 = 10 mm held by i0 = z0 sqrt(m g / k) = 1 A, which V0 = R i0 = 10 V sustains.
  s.operating_point = State{0.01, 0.0, 1.0};
  s.operating_input = 10.0;
  s.terminal_windows = {{0, "z_min", "", "hit the magnet"}, {0, "", "z_max", "dropped"}};
  s.default_step = -0.002;  // 2 mm toward the magnet
  s.scenarios = {plants::plant_scenario(
      "load", "a 0.02 N downward force on the ball from t = 2 s on (a tenth of its weight)",
      {{"F", 0.0196}, {"F_start", 2.0}, {"F_duration", kForever}})};
  return s;
}

}  // namespace tuner::maglev
