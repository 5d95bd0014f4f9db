#pragma once
// A bundled plant from its equations: the Plant and PlantFactory members that the cartpole,
// dc-motor and double-cartpole plugins share, written once over their model classes.
//
// A Model has
//   static constexpr std::size_t kStates;
//   explicit Model(const Constants&);                    // its physical constants
//   void rates(const double* s, double u, double disturbance, double* ds) const;
//   void input_rates(const double* s, double* b) const;   // d(ds)/du: the plant is affine in u
// and a Traits class names the plugin and its parameters:
//   using Model = ...;  using Parameters = ...;  // a ModelParameters<Constants>
//   static constexpr const char* kName;
//   static const OptionTable<Parameters>& table();  static PlantShape shape();
// The table (name, member, range, unit, text per parameter; the default is the member's value in
// a default-made Parameters) gives the factory's parameters() and the checked Parameters of a
// value vector, so the list, the order and the struct cannot drift apart.
// Header only: this folder has no CMakeLists.txt, so it is no plugin of its own.
#include <algorithm>
#include <array>
#include <memory>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "pulse.hpp"
#include "tuner/option_table.hpp"
#include "tuner/parameter.hpp"
#include "tuner/plant.hpp"

namespace tuner::plants {

// Final, so that step() and affine() inline Model::rates instead of calling derivative().
template <class Model>
class ModelPlant final : public Plant {
 public:
  ModelPlant(PlantShape shape, const Model& model, const Pulse& disturbance, double input_limit)
      : shape_(std::move(shape)), model_(model), disturbance_(disturbance), limit_(input_limit) {}

  const PlantShape& shape() const override { return shape_; }
  State derivative(const State& s, const PlantInput& in) const override { return rates(s, in); }
  // rk4_step() over the inlined equations: the same arithmetic as Plant::step, bit for bit, on
  // arrays of the model's own size, which the compiler keeps in registers (a State's twelve slots
  // and run-time size it keeps in memory).
  State step(const State& s, const PlantInput& in, double dt) const override {
    using Vector = std::array<double, Model::kStates>;
    Vector x;
    std::copy_n(s.data(), Model::kStates, x.begin());
    const Vector next = rk4_step(
        [this](const Vector& v, const PlantInput& u) {
          Vector d;
          model_.rates(v.data(), u.u, u.disturbance, d.data());
          return d;
        },
        x, in, dt);
    State out(Model::kStates);
    std::copy(next.begin(), next.end(), out.begin());
    return out;
  }
  // Analytic: f is the derivative at u = 0 (the default's f, bit for bit), b the model's exact
  // input column (where the default's difference of two derivatives rounds).
  AffineModel affine(const State& s, double disturbance) const override {
    AffineModel a{rates(s, {0.0, disturbance}), State(Model::kStates)};
    model_.input_rates(s.data(), a.b.data());
    return a;
  }
  double disturbance(double t) const override { return disturbance_.at(t); }
  double limit_input(double commanded) const override {
    return limit_ > 0.0 ? std::clamp(commanded, -limit_, limit_) : commanded;
  }

  const Model& model() const { return model_; }

 private:
  State rates(const State& s, const PlantInput& in) const {
    State ds(Model::kStates);
    model_.rates(s.data(), in.u, in.disturbance, ds.data());
    return ds;
  }

  PlantShape shape_;
  Model model_;
  Pulse disturbance_;
  double limit_;
};

// A scenario with the default reference (a unit step of the tracked output) and duration that
// sets some plant parameters.
inline PlantScenario plant_scenario(std::string name, std::string description,
                                    std::vector<std::pair<std::string, double>> overrides) {
  PlantScenario sc;
  sc.name = std::move(name);
  sc.description = std::move(description);
  sc.plant_overrides = std::move(overrides);
  return sc;
}

// What every model plant has beyond its model's constants: a disturbance pulse, an input limit
// (|u| <= limit, 0: no limit) and the limit of its terminal condition (which the engine reads by
// the parameter's name). A plant sets its own defaults in its constructor.
template <class ConstantsT>
struct ModelParameters : ConstantsT {
  using Constants = ConstantsT;
  double pulse = 0.0;  // the disturbance pulse's size, from pulse_start for pulse_duration
  double pulse_start = 0.0;
  double pulse_duration = Pulse::kForever;
  double input_limit = 0.0;
  double terminal_limit = 0.0;
};

template <class Traits>
using PlantOf = ModelPlant<typename Traits::Model>;

// The plant of Traits for values in Traits::table() order; throws UsageError naming a value of
// the wrong count, not finite or out of range.
template <class Traits>
PlantOf<Traits> make_plant(std::span<const double> values) {
  using Parameters = typename Traits::Parameters;
  const Parameters p = Traits::table().from_checked_values(values, Traits::kName);
  return PlantOf<Traits>(
      Traits::shape(),
      typename Traits::Model(static_cast<const typename Parameters::Constants&>(p)),
      Pulse{p.pulse, p.pulse_start, p.pulse_duration}, p.input_limit);
}

template <class Traits>
class ModelPlantFactory : public PlantFactory {
 public:
  ParameterList parameters() const override { return Traits::table().parameters(); }
  PlantShape shape() const override { return Traits::shape(); }
  std::unique_ptr<Plant> create(std::span<const double> values) const override {
    return std::make_unique<PlantOf<Traits>>(make_plant<Traits>(values));
  }
};

}  // namespace tuner::plants
