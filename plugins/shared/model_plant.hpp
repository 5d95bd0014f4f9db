#pragma once
// A bundled plant from its equations: the Plant and PlantFactory members that the cartpole,
// dc-motor, double-cartpole and maglev plugins share, written once over their model classes.
//
// A Model has
//   static constexpr std::size_t kStates;
//   explicit Model(const Constants&);                    // its physical constants
//   void rates(const double* s, double u, double disturbance, double* ds) const;
//   void input_rates(const double* s, double* b) const;   // d(ds)/du: the plant is affine in u
// and a Traits class names the plugin and its parameters:
//   using Model = ...;  using Parameters = ...;  // a ModelParameters<Constants>
//   static constexpr const char* kName;
//   static constexpr bool kOffersLanes;  // whether the plant offers its lanes (where they pay)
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
#include "tuner/lanes.hpp"
#include "tuner/option_table.hpp"
#include "tuner/parameter.hpp"
#include "tuner/plant.hpp"

namespace tuner::plants {

// A model's equations on arrays of its own size, which the compiler keeps in registers (a
// State's twelve slots and run-time size it keeps in memory), and its input limit: written once
// for the plant and its lanes, so that the two give the same bits.
template <class Model>
class ModelEquations {
 public:
  using Vector = std::array<double, Model::kStates>;

  ModelEquations(const Model& model, double input_limit) : model_(model), limit_(input_limit) {}

  Vector rates(const Vector& s, const PlantInput& in) const {
    Vector ds;
    model_.rates(s.data(), in.u, in.disturbance, ds.data());
    return ds;
  }
  // rk4_step() over the inlined equations: the same arithmetic as Plant::step, bit for bit.
  Vector step(const Vector& s, const PlantInput& in, double dt) const {
    return rk4_step([this](const Vector& x, const PlantInput& u) { return rates(x, u); }, s, in,
                    dt);
  }
  Vector input_rates(const Vector& s) const {
    Vector b;
    model_.input_rates(s.data(), b.data());
    return b;
  }
  // |u| <= the limit, 0 meaning none. NaN passes through (the engine fails its episode).
  double limit_input(double commanded) const {
    return limit_ > 0.0 ? std::clamp(commanded, -limit_, limit_) : commanded;
  }
  const Model& model() const { return model_; }

 private:
  Model model_;
  double limit_;
};

// The plant's lanes (tuner/lanes.hpp): each lane the scalar plant's operations, a plain loop over
// the lanes. Its sin and cos are the C library's, one lane at a time; what it saves is the
// engine's per-candidate work (a virtual call per step and per function, the scalar loop's
// checks), which the lanes do once for eight, and the lane controllers' SIMD.
template <class Model>
class ModelPlantLanes final : public PlantLanes {
 public:
  using Vector = typename ModelEquations<Model>::Vector;

  explicit ModelPlantLanes(const ModelEquations<Model>& equations) : equations_(equations) {}

  void step(const LaneState& s, const LaneValues& u, const LaneValues& disturbance, double dt,
            LaneState& next) const override {
    next.resize(Model::kStates);
    for (std::size_t l = 0; l < kLaneWidth; ++l)
      scatter(equations_.step(gather(s, l), {u[l], disturbance[l]}, dt), l, next);
  }
  void affine(const LaneState& s, const LaneValues& disturbance,
              LaneAffineModel& out) const override {
    out.f.resize(Model::kStates);
    out.b.resize(Model::kStates);
    for (std::size_t l = 0; l < kLaneWidth; ++l) {
      const Vector x = gather(s, l);
      scatter(equations_.rates(x, {0.0, disturbance[l]}), l, out.f);
      scatter(equations_.input_rates(x), l, out.b);
    }
  }
  void limit_input(const LaneValues& commanded, LaneValues& u) const override {
    for (std::size_t l = 0; l < kLaneWidth; ++l) u[l] = equations_.limit_input(commanded[l]);
  }

 private:
  static Vector gather(const LaneState& s, std::size_t l) {
    Vector x;
    for (std::size_t i = 0; i < Model::kStates; ++i) x[i] = s[i][l];
    return x;
  }
  static void scatter(const Vector& x, std::size_t l, LaneState& out) {
    for (std::size_t i = 0; i < Model::kStates; ++i) out[i][l] = x[i];
  }

  // A copy, not a reference to the plant's: make_plant returns the plant by value and the factory
  // moves it into place, which would leave a reference to the moved-from plant's equations.
  ModelEquations<Model> equations_;
};

// Final, so that step() and affine() inline Model::rates instead of calling derivative().
// kOffersLanes: lanes() gives the plant's lanes, or nullptr (the engine then runs it one
// candidate at a time) for a model whose lanes, a plain loop, would not pay.
template <class Model, bool kOffersLanes>
class ModelPlant final : public Plant {
 public:
  using Vector = typename ModelEquations<Model>::Vector;

  ModelPlant(PlantShape shape, const Model& model, const Pulse& disturbance, double input_limit)
      : shape_(std::move(shape)),
        equations_(model, input_limit),
        lanes_(equations_),
        disturbance_(disturbance) {}

  const PlantShape& shape() const override { return shape_; }
  State derivative(const State& s, const PlantInput& in) const override {
    return state_of(equations_.rates(vector_of(s), in));
  }
  State step(const State& s, const PlantInput& in, double dt) const override {
    return state_of(equations_.step(vector_of(s), in, dt));
  }
  // Analytic: f is the derivative at u = 0 (the default's f, bit for bit), b the model's exact
  // input column (where the default's difference of two derivatives rounds).
  AffineModel affine(const State& s, double disturbance) const override {
    const Vector x = vector_of(s);
    return {state_of(equations_.rates(x, {0.0, disturbance})), state_of(equations_.input_rates(x))};
  }
  double disturbance(double t) const override { return disturbance_.at(t); }
  double limit_input(double commanded) const override { return equations_.limit_input(commanded); }
  const PlantLanes* lanes() const override { return kOffersLanes ? &lanes_ : nullptr; }

  const Model& model() const { return equations_.model(); }

 private:
  static Vector vector_of(const State& s) {
    Vector x;
    std::copy_n(s.data(), Model::kStates, x.begin());
    return x;
  }
  static State state_of(const Vector& x) {
    State s(Model::kStates);
    std::copy(x.begin(), x.end(), s.begin());
    return s;
  }

  PlantShape shape_;
  ModelEquations<Model> equations_;
  ModelPlantLanes<Model> lanes_;
  Pulse disturbance_;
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
using PlantOf = ModelPlant<typename Traits::Model, Traits::kOffersLanes>;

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
