// An out-of-tree plant: a mass on a spring and a damper, pushed by a force.
//
//     m x_dd = u - c x_dot - k x        s = [x, x_dot], u the force (N)
//
// Its shape: two states, the input `u` limited by `u_max`, the position tracked, and a terminal
// condition |x| >= x_max (the mass hits its end stops), so an unstable closed loop ends early.
//
// It also offers lanes (tuner/lanes.hpp): 8 candidates' steps per call, each lane the scalar
// step's operations (rk4_step over the same rates), so that lanes and the scalar path give the
// same bits. A plain loop over the lanes; the compiler may vectorize it.
#include <algorithm>
#include <array>
#include <memory>
#include <span>

#include "tuner/error.hpp"
#include "tuner/lanes.hpp"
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

// The equations, for a State (the scalar interface) and a lane's std::array alike.
struct MassSpringDamperRates {
  double inverse_mass, c, k;
  template <class Vector>
  Vector operator()(const Vector& s, const tuner::PlantInput& in) const {
    Vector rates = s;
    rates[0] = s[1];
    rates[1] = (in.u - c * s[1] - k * s[0]) * inverse_mass;
    return rates;
  }
};

// The force actually applied for a commanded one (the plant and its lanes share it, so that both
// give the same bits).
double limit_force(double u, double u_max) {
  return u_max > 0.0 ? std::clamp(u, -u_max, u_max) : u;
}

class MassSpringDamperLanes final : public tuner::PlantLanes {
 public:
  MassSpringDamperLanes(const MassSpringDamperRates& rates, double u_max)
      : rates_(rates), u_max_(u_max) {}

  void step(const tuner::LaneState& s, const tuner::LaneValues& u,
            const tuner::LaneValues& disturbance, double dt,
            tuner::LaneState& next) const override {
    next.resize(2);
    for (std::size_t l = 0; l < tuner::kLaneWidth; ++l) {
      const std::array<double, 2> x{s[0][l], s[1][l]};
      const std::array<double, 2> x_next = tuner::rk4_step(rates_, x, {u[l], disturbance[l]}, dt);
      next[0][l] = x_next[0];
      next[1][l] = x_next[1];
    }
  }
  // ds/dt = f + b u: f the rates at u = 0, b = [0, 1/m] (what Plant::affine computes).
  void affine(const tuner::LaneState& s, const tuner::LaneValues& disturbance,
              tuner::LaneAffineModel& out) const override {
    out.f.resize(2);
    out.b.resize(2);
    for (std::size_t l = 0; l < tuner::kLaneWidth; ++l) {
      const std::array<double, 2> f =
          rates_(std::array<double, 2>{s[0][l], s[1][l]}, tuner::PlantInput{0.0, disturbance[l]});
      out.f[0][l] = f[0];
      out.f[1][l] = f[1];
      out.b[0][l] = 0.0;
      out.b[1][l] = rates_.inverse_mass;
    }
  }
  // API 7: the input limit for every lane in one call.
  void limit_input(const tuner::LaneValues& commanded, tuner::LaneValues& u) const override {
    for (std::size_t l = 0; l < tuner::kLaneWidth; ++l) u[l] = limit_force(commanded[l], u_max_);
  }

 private:
  MassSpringDamperRates rates_;
  double u_max_;
};

class MassSpringDamper final : public tuner::Plant {
 public:
  MassSpringDamper(double m, double c, double k, double u_max)
      : rates_{1.0 / m, c, k}, u_max_(u_max), lanes_(rates_, u_max) {}

  const tuner::PlantShape& shape() const override { return shape_; }

  tuner::State derivative(const tuner::State& s, const tuner::PlantInput& in) const override {
    return rates_(s, in);
  }
  tuner::State step(const tuner::State& s, const tuner::PlantInput& in, double dt) const override {
    return tuner::rk4_step(rates_, s, in, dt);
  }
  tuner::AffineModel affine(const tuner::State& s, double disturbance) const override {
    return {rates_(s, {0.0, disturbance}), tuner::State{0.0, rates_.inverse_mass}};
  }
  double disturbance(double) const override { return 0.0; }
  double limit_input(double u) const override { return limit_force(u, u_max_); }
  const tuner::PlantLanes* lanes() const override { return &lanes_; }

 private:
  MassSpringDamperRates rates_;
  double u_max_;
  tuner::PlantShape shape_ = msd_shape();
  MassSpringDamperLanes lanes_;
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
