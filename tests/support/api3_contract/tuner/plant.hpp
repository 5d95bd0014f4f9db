#pragma once
// COPY of the API 3 contract's plant.hpp (tests/support/api3_contract/README.md).
#include <cstddef>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "tuner/plugin_base.hpp"
#include "tuner/state.hpp"

namespace tuner {

struct Quantity {
  std::string name;
  std::string unit;
  std::string description;
};
struct PositionTiltIndices {
  std::size_t position, velocity, tilt, tilt_rate;
};
struct TerminalCondition {
  std::size_t state;
  std::string limit_parameter;
  std::string what;
};
struct PlantScenario {
  std::string name;
  std::string description;
  std::vector<std::pair<std::string, double>> plant_overrides;
};
struct PlantShape {
  std::vector<Quantity> states;
  Quantity input;
  std::string input_limit_parameter;
  std::size_t tracked_state = 0;
  std::optional<TerminalCondition> terminal;
  std::optional<PositionTiltIndices> position_tilt;
  State operating_point;
  double operating_input = 0.0;
  std::vector<PlantScenario> scenarios;
};
struct PlantInput {
  double u = 0.0;
  double disturbance = 0.0;
};

class Plant {
 public:
  virtual ~Plant();
  virtual const PlantShape& shape() const = 0;
  virtual State derivative(const State& s, const PlantInput& in) const = 0;
  virtual double disturbance(double t) const = 0;
  virtual double limit_input(double commanded) const = 0;
  virtual AffineModel affine(const State& s, double disturbance) const;
  virtual State step(const State& s, const PlantInput& in, double dt) const;
};

template <class Derivative>
State rk4_step(const Derivative& derivative, const State& s, const PlantInput& in, double dt) {
  const std::size_t n = s.size();
  const auto axpy = [&s, n](double h, const State& k) {
    State r(n);
    for (std::size_t i = 0; i < n; ++i) r[i] = s[i] + h * k[i];
    return r;
  };
  const State k1 = derivative(s, in);
  const State k2 = derivative(axpy(0.5 * dt, k1), in);
  const State k3 = derivative(axpy(0.5 * dt, k2), in);
  const State k4 = derivative(axpy(dt, k3), in);
  State next(n);
  for (std::size_t i = 0; i < n; ++i)
    next[i] = s[i] + dt / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
  return next;
}

class PlantFactory : public PluginFactory {
 public:
  virtual PlantShape shape() const = 0;
  virtual std::unique_ptr<Plant> create(std::span<const double> values) const = 0;
};

}  // namespace tuner
