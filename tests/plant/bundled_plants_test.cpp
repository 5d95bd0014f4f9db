// The cartpole, dc-motor, double-cartpole and maglev plugins' plants: their shapes and parameters
// agree, they compute the equations of their model headers (whose physics the *_physics_test files
// check), step() is the engine's RK4 bit for bit, affine() is exact, and the disturbance pulse,
// the input limit and bad values behave.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <memory>
#include <ostream>
#include <random>
#include <string>
#include <vector>

#include "../support/option_table_rows.hpp"
#include "cartpole.hpp"
#include "dc_motor.hpp"
#include "double_cartpole.hpp"
#include "maglev.hpp"
#include "tuner/error.hpp"
#include "tuner/lanes.hpp"

namespace tuner {
namespace {

struct Case {
  std::string name;
  std::shared_ptr<const PlantFactory> factory;
  // The model's equations for the default values: ds = rates(s, u, d).
  std::function<void(const double*, double, double, double*)> rates;
  double input_scale;  // random inputs in +- this
  bool lanes;          // whether the plant offers lanes
};

void PrintTo(const Case& c, std::ostream* os) { *os << c.name; }

template <class Traits>
Case make_case(double input_scale) {
  auto factory = std::make_shared<plants::ModelPlantFactory<Traits>>();
  using Parameters = typename Traits::Parameters;
  const Parameters defaults;
  const typename Traits::Model model(static_cast<const typename Parameters::Constants&>(defaults));
  return {Traits::kName, factory,
          [model](const double* s, double u, double d, double* ds) { model.rates(s, u, d, ds); },
          input_scale, Traits::kOffersLanes};
}

std::vector<Case> cases() {
  return {make_case<cartpole::CartpoleTraits>(12.0), make_case<dc_motor::DcMotorTraits>(24.0),
          make_case<double_cartpole::DoubleCartpoleTraits>(40.0),
          make_case<maglev::MaglevTraits>(30.0)};
}

class BundledPlant : public ::testing::TestWithParam<Case> {
 protected:
  std::unique_ptr<Plant> make(const std::vector<std::pair<std::string, double>>& overrides = {}) {
    const ParameterList params = GetParam().factory->parameters();
    std::vector<double> values = default_values(params);
    for (const auto& [name, value] : overrides)
      values.at(find_parameter(params, name).value()) = value;
    return GetParam().factory->create(values);
  }

  // Random states (angles within +-1 rad, rates within +-5) and inputs.
  struct Sample {
    State s;
    PlantInput in;
  };
  std::vector<Sample> samples(std::size_t n, unsigned seed = 14) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    std::vector<Sample> out;
    const std::size_t dim = GetParam().factory->shape().states.size();
    for (std::size_t k = 0; k < n; ++k) {
      State s(dim);
      for (std::size_t i = 0; i < dim; ++i) s[i] = (i % 2 ? 5.0 : 1.0) * unit(rng);
      out.push_back({s, {GetParam().input_scale * unit(rng), unit(rng)}});
    }
    return out;
  }
};

TEST_P(BundledPlant, ShapeNamesExistingParametersAndFitsTheState) {
  const PlantShape shape = GetParam().factory->shape();
  const ParameterList params = GetParam().factory->parameters();
  const std::size_t n = shape.states.size();
  EXPECT_NO_THROW(validate(shape, GetParam().name));  // the engine's own check of a shape
  EXPECT_GE(n, 2u);
  EXPECT_EQ(shape.operating_point.size(), n);
  EXPECT_LT(shape.tracked_state, n);
  EXPECT_TRUE(find_parameter(params, shape.input_limit_parameter)) << shape.input_limit_parameter;
  // Every end condition, a symmetric limit or a window (maglev's gap), on a state of the plant
  // and bounded by parameters of its own.
  const std::vector<TerminalWindow> ends = end_conditions(shape);
  ASSERT_FALSE(ends.empty());
  for (const TerminalWindow& w : ends) {
    EXPECT_LT(w.state, n);
    for (std::string bound : {w.lower_parameter, w.upper_parameter}) {
      if (bound.starts_with('-')) bound.erase(0, 1);
      if (!bound.empty()) EXPECT_TRUE(find_parameter(params, bound)) << bound;
    }
  }
  ASSERT_FALSE(shape.scenarios.empty());
  for (const PlantScenario& sc : shape.scenarios)
    for (const auto& [name, value] : sc.plant_overrides) {
      const auto i = find_parameter(params, name);
      ASSERT_TRUE(i) << sc.name << ": " << name;
      EXPECT_GE(value, params[*i].lower);
      EXPECT_LE(value, params[*i].upper);
    }
  for (const Quantity& q : shape.states) EXPECT_FALSE(q.name.empty() || q.unit.empty());
  // The created plant says the same as its factory.
  const auto plant = make();
  ASSERT_EQ(plant->shape().states.size(), n);
  for (std::size_t i = 0; i < n; ++i)
    EXPECT_EQ(plant->shape().states[i].name, shape.states[i].name);
  EXPECT_EQ(plant->shape().input.name, shape.input.name);
}

TEST_P(BundledPlant, OperatingPointIsAnEquilibrium) {
  const auto plant = make();
  const PlantShape& shape = plant->shape();
  const State ds = plant->derivative(shape.operating_point, {shape.operating_input, 0.0});
  ASSERT_EQ(ds.size(), shape.states.size());
  // Exactly 0 where the equilibrium is 0 = 0 (the pendulums upright, the motor at rest); maglev's
  // g - k i0^2 / (m z0^2) rounds to a few ulps of g.
  for (double v : ds) EXPECT_NEAR(v, 0.0, 1e-13);
}

// The plugin's derivative() hands the state, input and disturbance to its model header's rates()
// with the default parameters, each in its place. The equations themselves are checked against
// independent SymPy models derived from the Lagrangians (tests/independent, ctest -R
// independent_plants_check) and by the *_physics_test files.
TEST_P(BundledPlant, DerivativePassesStateInputAndDisturbanceToTheModelsRates) {
  const auto plant = make();
  for (const Sample& x : samples(200)) {
    const State ds = plant->derivative(x.s, x.in);
    State want(x.s.size());
    GetParam().rates(x.s.data(), x.in.u, x.in.disturbance, want.data());
    EXPECT_EQ(ds, want);
  }
}

TEST_P(BundledPlant, StepIsTheEnginesRungeKuttaBitForBit) {
  const auto plant = make();
  for (const Sample& x : samples(200, 3)) {
    const State inlined = plant->step(x.s, x.in, 1e-3);
    const State generic = plant->Plant::step(x.s, x.in, 1e-3);  // rk4_step over derivative()
    EXPECT_EQ(inlined, generic);
  }
}

TEST_P(BundledPlant, AffineModelIsExact) {
  const auto plant = make();
  for (const Sample& x : samples(200, 5)) {
    const AffineModel a = plant->affine(x.s, x.in.disturbance);
    const State at_zero = plant->derivative(x.s, {0.0, x.in.disturbance});
    const State at_u = plant->derivative(x.s, x.in);
    EXPECT_EQ(a.f, at_zero);
    ASSERT_EQ(a.b.size(), x.s.size());
    for (std::size_t i = 0; i < x.s.size(); ++i)
      EXPECT_NEAR(a.f[i] + a.b[i] * x.in.u, at_u[i], 1e-12 * (1.0 + std::abs(at_u[i])));
  }
}

// Lane l of the plant's lanes is the scalar plant for lane l's state and input, bit for bit:
// step, affine and the input limit (NaN commands included, which must not throw).
TEST_P(BundledPlant, LanesAreTheScalarPlantLaneByLane) {
  const auto plant = make({{GetParam().factory->shape().input_limit_parameter, 5.0}});
  const PlantLanes* lanes = plant->lanes();
  ASSERT_EQ(lanes != nullptr, GetParam().lanes);
  if (!lanes) return;
  const std::vector<Sample> x = samples(kLaneWidth, 9);
  const std::size_t n = x[0].s.size();
  LaneState s(n), next, stale(n);
  LaneValues u, d, commanded, limited;
  for (std::size_t l = 0; l < kLaneWidth; ++l) {
    s.set_lane(l, x[l].s);
    u[l] = x[l].in.u;
    d[l] = x[l].in.disturbance;
    commanded[l] = l == 3 ? std::nan("") : 3.0 * x[l].in.u;
  }
  lanes->step(s, u, d, 1e-3, next);
  LaneAffineModel affine{stale, stale};
  lanes->affine(s, d, affine);
  EXPECT_NO_THROW(lanes->limit_input(commanded, limited));
  ASSERT_EQ(next.size(), n);
  for (std::size_t l = 0; l < kLaneWidth; ++l) {
    EXPECT_EQ(next.lane(l), plant->step(x[l].s, x[l].in, 1e-3)) << "lane " << l;
    const AffineModel a = plant->affine(x[l].s, x[l].in.disturbance);
    EXPECT_EQ(affine.f.lane(l), a.f) << "lane " << l;
    EXPECT_EQ(affine.b.lane(l), a.b) << "lane " << l;
    if (l == 3)
      EXPECT_TRUE(std::isnan(limited[l]));
    else
      EXPECT_EQ(limited[l], plant->limit_input(commanded[l])) << "lane " << l;
  }
}

TEST_P(BundledPlant, DisturbanceIsAPulseAndTheInputLimitClamps) {
  const PlantShape shape = GetParam().factory->shape();
  const PlantScenario& sc = shape.scenarios.front();
  std::vector<std::pair<std::string, double>> overrides = sc.plant_overrides;
  overrides.emplace_back(shape.input_limit_parameter, 5.0);
  const auto plant = make(overrides);
  const double value = sc.plant_overrides[0].second, start = sc.plant_overrides[1].second;
  EXPECT_EQ(plant->disturbance(0.0), 0.0);
  EXPECT_EQ(plant->disturbance(start - 1e-3), 0.0);
  EXPECT_EQ(plant->disturbance(start), value);
  EXPECT_EQ(plant->disturbance(start + 0.05), value);
  EXPECT_EQ(plant->limit_input(7.0), 5.0);
  EXPECT_EQ(plant->limit_input(-7.0), -5.0);
  EXPECT_EQ(plant->limit_input(3.0), 3.0);
  EXPECT_EQ(make({{shape.input_limit_parameter, 0.0}})->limit_input(1e6), 1e6);  // 0: no limit
  EXPECT_EQ(make()->disturbance(start), 0.0);                                    // none by default
}

TEST_P(BundledPlant, RefusesOutOfRangeValuesNamingThem) {
  const ParameterList params = GetParam().factory->parameters();
  std::vector<double> values = default_values(params);
  values[0] = -1.0;  // a mass or a resistance: strictly positive
  try {
    GetParam().factory->create(values);
    FAIL() << "accepted " << params[0].name << " = -1";
  } catch (const UsageError& e) {
    EXPECT_NE(std::string(e.what()).find(GetParam().name + ": " + params[0].name + " = -1"),
              std::string::npos)
        << e.what();
  }
  values = default_values(params);
  values.pop_back();
  EXPECT_THROW(GetParam().factory->create(values), UsageError);
}

// Each row of a plant's parameter table names a member of its own.
TEST(BundledPlantTables, EveryParameterIsAMemberOfItsOwn) {
  testing::expect_one_member_per_row(cartpole::CartpoleTraits::table(), "cartpole");
  testing::expect_one_member_per_row(dc_motor::DcMotorTraits::table(), "dc-motor");
  testing::expect_one_member_per_row(double_cartpole::DoubleCartpoleTraits::table(),
                                     "double-cartpole");
  testing::expect_one_member_per_row(maglev::MaglevTraits::table(), "maglev");
}

INSTANTIATE_TEST_SUITE_P(Plants, BundledPlant, ::testing::ValuesIn(cases()), [](const auto& info) {
  std::string n = info.param.name;
  for (char& c : n)
    if (c == '-') c = '_';
  return n;
});

}  // namespace
}  // namespace tuner
