// An out-of-tree 6-state plant: three masses in a chain, the first tied to a wall, each joined to
// the next by a spring and a damper, a force pushing the first; the last one's position is tracked.
//
//     wall -k1,c1- m1 -k2,c2- m2 -k3,c3- m3        u acts on m1
//     m1 x1_dd = u - k1 x1 - c1 x1_dot + k2 (x2 - x1) + c2 (x2_dot - x1_dot)
//     m2 x2_dd = - k2 (x2 - x1) - c2 (x2_dot - x1_dot) + k3 (x3 - x2) + c3 (x3_dot - x2_dot)
//     m3 x3_dd = - k3 (x3 - x2) - c3 (x3_dot - x2_dot)
//
// s = [x1, x1_dot, x2, x2_dot, x3, x3_dot]; |x3| >= x_max (the last mass hits its end stop) ends
// an episode, so an unstable closed loop ends early.
#include <algorithm>
#include <memory>
#include <span>

#include "tuner/error.hpp"
#include "tuner/plant.hpp"
#include "tuner/plugin.hpp"

namespace {

tuner::PlantShape chain_shape() {
  tuner::PlantShape s;
  s.states = {{"x1", "m", "position of the first mass"},  {"x1_dot", "m/s", "its velocity"},
              {"x2", "m", "position of the second mass"}, {"x2_dot", "m/s", "its velocity"},
              {"x3", "m", "position of the last mass"},   {"x3_dot", "m/s", "its velocity"}};
  s.input = {"u", "N", "force on the first mass"};
  s.input_limit_parameter = "u_max";
  s.tracked_state = 4;
  s.terminal = tuner::TerminalCondition{4, "x_max", "hit its end stop"};
  s.operating_point = tuner::State(6);  // at rest with every spring relaxed, u = 0
  return s;
}

struct Chain {
  double m1, m2, m3, k1, k2, k3, c1, c2, c3;
};

class ThreeMassChain final : public tuner::Plant {
 public:
  ThreeMassChain(const Chain& p, double u_max) : p_(p), u_max_(u_max) {}

  const tuner::PlantShape& shape() const override { return shape_; }

  tuner::State derivative(const tuner::State& s, const tuner::PlantInput& in) const override {
    // The force each coupling (wall-m1, m1-m2, m2-m3) pulls its right-hand mass back with.
    const double f1 = p_.k1 * s[0] + p_.c1 * s[1];
    const double f2 = p_.k2 * (s[2] - s[0]) + p_.c2 * (s[3] - s[1]);
    const double f3 = p_.k3 * (s[4] - s[2]) + p_.c3 * (s[5] - s[3]);
    return {s[1], (in.u - f1 + f2) / p_.m1, s[3], (f3 - f2) / p_.m2, s[5], -f3 / p_.m3};
  }
  double disturbance(double) const override { return 0.0; }
  double limit_input(double u) const override {
    return u_max_ > 0.0 ? std::clamp(u, -u_max_, u_max_) : u;
  }

 private:
  Chain p_;
  double u_max_;
  tuner::PlantShape shape_ = chain_shape();
};

class ThreeMassChainFactory final : public tuner::PlantFactory {
 public:
  // Name, default, accepted range, unit, description; values arrive in this order.
  tuner::ParameterList parameters() const override {
    return {
        {"m1", 1.0, 1e-6, 1e6, "kg", "first mass (pushed)"},
        {"m2", 1.0, 1e-6, 1e6, "kg", "second mass"},
        {"m3", 1.0, 1e-6, 1e6, "kg", "last mass (tracked)"},
        {"k1", 4.0, 0.0, 1e6, "N/m", "spring from the wall to the first mass"},
        {"k2", 4.0, 0.0, 1e6, "N/m", "spring between the first and second masses"},
        {"k3", 4.0, 0.0, 1e6, "N/m", "spring between the second and last masses"},
        {"c1", 0.2, 0.0, 1e6, "N s/m", "damper beside k1"},
        {"c2", 0.2, 0.0, 1e6, "N s/m", "damper beside k2"},
        {"c3", 0.2, 0.0, 1e6, "N s/m", "damper beside k3"},
        {"u_max", 0.0, 0.0, 1e6, "N", "force limit |u| <= u_max (0: none)"},
        {"x_max", 5.0, 1e-6, 1e6, "m", "end stop: |x3| >= x_max ends an episode"},
    };
  }
  tuner::PlantShape shape() const override { return chain_shape(); }
  std::unique_ptr<tuner::Plant> create(std::span<const double> v) const override {
    tuner::check_values(parameters(), v, "three-mass-chain");
    return std::make_unique<ThreeMassChain>(
        Chain{v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7], v[8]}, v[9]);
  }
};

}  // namespace

TUNER_PLUGIN(tuner::PluginKind::plant, "three-mass-chain", "1.0.0",
             "three masses in a chain on springs and dampers, pushed at the first (6 states)",
             ThreeMassChainFactory)
