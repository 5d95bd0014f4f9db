// An out-of-tree plant: a mass on a spring and a damper, pushed by a force.
//
//     m x_dd = u - c x_dot - k x        s = [x, x_dot], u the force (N)
//
// Its shape: two states, the input `u` limited by `u_max`, the position tracked, and a terminal
// condition |x| >= x_max (the mass hits its end stops), so an unstable closed loop ends early.
#include <algorithm>
#include <memory>
#include <span>

#include "tuner/error.hpp"
#include "tuner/plant.hpp"
#include "tuner/plugin.hpp"

namespace {

tuner::PlantShape msd_shape() {
  tuner::PlantShape s;
  s.states = {{"x", "m", "position of the mass"}, {"x_dot", "m/s", "its velocity"}};
  s.input = {"u", "N", "force on the mass"};
  s.input_limit_parameter = "u_max";
  s.tracked_state = 0;
  s.terminal = tuner::TerminalCondition{0, "x_max", "hit its end stop"};
  s.operating_point = tuner::State(2);  // at rest at x = 0, u = 0
  return s;
}

class MassSpringDamper final : public tuner::Plant {
 public:
  MassSpringDamper(double m, double c, double k, double u_max)
      : inverse_mass_(1.0 / m), c_(c), k_(k), u_max_(u_max) {}

  const tuner::PlantShape& shape() const override { return shape_; }

  tuner::State derivative(const tuner::State& s, const tuner::PlantInput& in) const override {
    return {s[1], (in.u - c_ * s[1] - k_ * s[0]) * inverse_mass_};
  }
  double disturbance(double) const override { return 0.0; }
  double limit_input(double u) const override {
    return u_max_ > 0.0 ? std::clamp(u, -u_max_, u_max_) : u;
  }

 private:
  double inverse_mass_, c_, k_, u_max_;
  tuner::PlantShape shape_ = msd_shape();
};

class MassSpringDamperFactory final : public tuner::PlantFactory {
 public:
  // Name, default, accepted range, unit, description; values arrive in this order.
  tuner::ParameterList parameters() const override {
    return {
        {"m", 1.0, 1e-6, 1e6, "kg", "mass"},
        {"c", 0.2, 0.0, 1e6, "N s/m", "damping"},
        {"k", 4.0, 0.0, 1e6, "N/m", "spring stiffness"},
        {"u_max", 0.0, 0.0, 1e6, "N", "force limit |u| <= u_max (0: none)"},
        {"x_max", 5.0, 1e-6, 1e6, "m", "end stops: |x| >= x_max ends an episode"},
    };
  }
  tuner::PlantShape shape() const override { return msd_shape(); }
  std::unique_ptr<tuner::Plant> create(std::span<const double> v) const override {
    tuner::check_values(parameters(), v, "mass-spring-damper");
    return std::make_unique<MassSpringDamper>(v[0], v[1], v[2], v[3]);
  }
};

}  // namespace

TUNER_PLUGIN(tuner::PluginKind::plant, "mass-spring-damper", "1.0.0",
             "a mass on a spring and a damper pushed by a force (2 states)",
             MassSpringDamperFactory)
