// The virtual step() and affine() of the Plant interface: what a plant that writes only
// derivative() gets by default, and twsb's overrides (an inlined RK4 step, the analytic affine
// model) against those defaults, directly and through the loaded plugin.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "../support/option_table_rows.hpp"
#include "tuner/parameter.hpp"
#include "tuner/registry.hpp"
#include "twsb_test_support.hpp"

namespace tuner::twsb {
namespace {

using testing::make_twsb;

// Each row of twsb's parameter table names a member of its own, and the plugin lists the table.
TEST(TwsbParameterTable, EveryParameterIsAMemberOfItsOwn) {
  const auto& table = TwsbParameters::table();
  tuner::testing::expect_one_member_per_row(table, "twsb");
  EXPECT_EQ(parameter_names(TwsbFactory().parameters()), parameter_names(table.parameters()));
  EXPECT_EQ(default_values(twsb_parameters()), table.values(TwsbParameters{}));
}

// A user's plant as API version 1 wrote it: derivative() only. x_dd = Va + force, theta_dd = -2 Va,
// so RK4 is exact on it and its affine form is known.
class DoubleIntegrator : public Plant {
 public:
  const PlantShape& shape() const override { return tuner::testing::shared_position_tilt_shape(); }
  State derivative(const State& s, const PlantInput& in) const override {
    return {s[kXDot], in.u + in.disturbance, s[kThetaDot], -2.0 * in.u};
  }
  double disturbance(double) const override { return 0.0; }
  double limit_input(double v) const override { return v; }
};

TEST(PlantDefaults, APlantWithOnlyADerivativeGetsRungeKuttaAndItsAffineModel) {
  const DoubleIntegrator p;
  const Plant& plant = p;
  const State s{1.0, 0.5, 0.1, -0.25};
  const double dt = 0.01, va = 3.0, force = 1.0;
  const State next = plant.step(s, {va, force}, dt);
  EXPECT_NEAR(next[kX], 1.0 + 0.5 * dt + 0.5 * (va + force) * dt * dt, 1e-15);
  EXPECT_NEAR(next[kXDot], 0.5 + (va + force) * dt, 1e-15);
  EXPECT_NEAR(next[kTheta], 0.1 - 0.25 * dt - va * dt * dt, 1e-15);
  EXPECT_NEAR(next[kThetaDot], -0.25 - 2.0 * va * dt, 1e-15);
  const AffineModel m = plant.affine(s, force);
  EXPECT_EQ(m.f[kXDot], force);
  EXPECT_EQ(m.f[kThetaDot], 0.0);
  EXPECT_EQ(m.b[kXDot], 1.0);
  EXPECT_EQ(m.b[kThetaDot], -2.0);
}

// Random states over and beyond what episodes visit, with and without payload and force.
struct Sample {
  State s;
  double voltage, force;
};
std::vector<Sample> samples(int n) {
  std::mt19937_64 rng(2024);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::vector<Sample> out;
  for (int i = 0; i < n; ++i)
    out.push_back({{unit(rng), 2.0 * unit(rng), 1.5 * unit(rng), 5.0 * unit(rng)},
                   24.0 * unit(rng),
                   i % 2 ? 30.0 * unit(rng) : 0.0});
  return out;
}

TEST(TwsbOverrides, AnalyticAffineModelIsTheFiniteDifferenceDefaultToRounding) {
  for (const TwsbPlant& p : {make_twsb(), make_twsb({{"M", 3.0}, {"y", 1.5}, {"Z", 0.3}})}) {
    double worst = 0.0;
    for (const Sample& x : samples(500)) {
      const AffineModel analytic = p.affine(x.s, x.force);
      const AffineModel difference = p.Plant::affine(x.s, x.force);  // the default
      for (const std::size_t q : {kXDot, kThetaDot}) {               // the acceleration rows
        // f is the same expressions at Va = 0: the same bits.
        EXPECT_EQ(analytic.f[q], difference.f[q]);
        const double relative = std::abs(analytic.b[q] - difference.b[q]) / std::abs(analytic.b[q]);
        EXPECT_LE(relative, 1e-12) << "b[" << q << "] at theta = " << x.s[kTheta];
        worst = std::max(worst, relative);
      }
    }
    // Not the same computation: the default's subtraction rounds somewhere.
    EXPECT_GT(worst, 0.0);
  }
}

TEST(TwsbOverrides, InlinedStepIsTheDefaultRungeKuttaBitForBit) {
  const TwsbPlant p = make_twsb({{"M", 3.0}, {"y", 1.5}});
  for (const Sample& x : samples(500)) {
    const State inlined = p.step(x.s, {x.voltage, x.force}, 1e-3);
    const State by_default = p.Plant::step(x.s, {x.voltage, x.force}, 1e-3);
    for (std::size_t i = 0; i < inlined.size(); ++i) EXPECT_EQ(inlined[i], by_default[i]);
  }
}

TEST(TwsbOverrides, TheLoadedPluginForwardsTheAnalyticAffineModel) {
  const PluginRegistry registry(PluginRegistry::default_folders({}));
  const std::shared_ptr<const PlantFactory> factory = registry.plant("twsb");
  const std::unique_ptr<Plant> loaded = factory->create(default_values(factory->parameters()));
  ASSERT_NE(loaded, nullptr);
  const TwsbPlant direct = make_twsb();
  bool default_differs = false;
  for (const Sample& x : samples(200)) {
    const AffineModel a = loaded->affine(x.s, x.force);
    const AffineModel b = direct.affine(x.s, x.force);
    const AffineModel by_default = direct.Plant::affine(x.s, x.force);
    for (const std::size_t q : {kXDot, kThetaDot}) {  // the acceleration rows
      EXPECT_EQ(a.b[q], b.b[q]);
      EXPECT_EQ(a.f[q], b.f[q]);
      default_differs = default_differs || by_default.b[q] != b.b[q];
    }
    const State stepped = loaded->step(x.s, {x.voltage, x.force}, 1e-3);
    EXPECT_EQ(stepped, direct.step(x.s, {x.voltage, x.force}, 1e-3));
  }
  // Else this test could not tell forwarding from the default.
  EXPECT_TRUE(default_differs);
}

}  // namespace
}  // namespace tuner::twsb
