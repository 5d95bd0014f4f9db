// The mismc controller: the Adaline's LMS rule, its sign, bounded weights, the defaults.
#include "mismc.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "closed_loop.hpp"
#include "ismc.hpp"
#include "tuner/error.hpp"
#include "twsb.hpp"

namespace tuner {
namespace {

constexpr double kDt = 1e-3;

IntegralSlidingModeOptions x_loop(double lambda, double k, double l1, double l2, double phi) {
  IntegralSlidingModeOptions o;
  o.loops[kLoopX] = {lambda, k, l1, l2};
  o.enabled = {true, false};
  o.phi = phi;
  o.dt = kDt;
  return o;
}

TEST(Mismc, ParametersAreTheNineIsmcOnesThenGammaAndTheWeightLimit) {
  const ParameterList ismc = ismc::ismc_parameters();
  const ParameterList mismc = mismc::mismc_parameters();
  ASSERT_EQ(mismc.size(), ismc.size() + 2);
  for (std::size_t i = 0; i < ismc.size(); ++i) EXPECT_EQ(mismc[i].name, ismc[i].name);
  EXPECT_EQ(mismc[9].name, "gamma");
  EXPECT_EQ(mismc[10].name, "weight_limit");
  EXPECT_GE(mismc[9].lower, 0.0);
}

TEST(Mismc, WeightsMoveByTheLmsRuleOneStepByHand) {
  // x_dd = -2 x_dot + 3 Va. lambda 1, k 2, l1 = l2 = 0, phi 0.5, gamma 0.1.
  const test::SingleAxisPlant model(2.0, 3.0);
  mismc::AdalineOptions adaline;
  adaline.learning_rate = 0.1;
  mismc::MismcController c(x_loop(1.0, 2.0, 0.0, 0.0, 0.5), adaline, model);

  // Step 0 at rest on x_d = 0: s = 0, nothing to learn; W = [1, 0].
  EXPECT_DOUBLE_EQ(c.update(0.0, State(4), Reference{}), 0.0);
  EXPECT_EQ(c.weights(kLoopX)[0], 1.0);
  EXPECT_EQ(c.weights(kLoopX)[1], 0.0);

  // Step 1 moving backward at 0.1 m/s: e = 0, e_dot = 0.1, z unchanged (0), so s = 0.1;
  // switching = k/b sat(s/phi) = 2/3 * 0.2; the output still uses W = [1, 0]; f = -2 * -0.1.
  const State moving{0.0, -0.1, 0.0, 0.0};
  const double switching = 2.0 / 3.0 * 0.2;
  EXPECT_NEAR(c.update(kDt, moving, Reference{}), -0.2 / 3.0 + switching, 1e-15);
  // LMS error s/b = 0.1/3: W <- W + 0.1 * (0.1/3) * [switching, 1].
  EXPECT_NEAR(c.weights(kLoopX)[0], 1.0 + 0.1 * (0.1 / 3.0) * switching, 1e-15);
  EXPECT_NEAR(c.weights(kLoopX)[1], 0.1 * (0.1 / 3.0), 1e-15);
}

TEST(Mismc, LearningDrivesTheSlidingVariableToZeroUnderAnUnknownPush) {
  // The plant has a constant acceleration 0.5 m/s^2 its model does not know. ISMC settles with
  // s_dot = -k sat(s/phi) - 0.5 = 0, i.e. s = -0.5 phi / k = -0.25; the Adaline's bias, trained
  // with the LMS error s/b, integrates s until it cancels the push and s returns to 0.
  const test::SingleAxisPlant plant(2.0, 3.0, 0.5);
  const test::SingleAxisPlant model(2.0, 3.0);
  const IntegralSlidingModeOptions law = x_loop(1.0, 1.0, 4.0, 4.0, 0.5);
  ismc::IsmcController ismc(law, model);
  mismc::AdalineOptions adaline;
  adaline.learning_rate = 1e-3;
  mismc::MismcController mismc(law, adaline, model);
  test::run_closed_loop(plant, ismc, test::unit_step, 20000, kDt);
  test::run_closed_loop(plant, mismc, test::unit_step, 20000, kDt);
  EXPECT_NEAR(ismc.terms()[kLoopX].s, -0.25, 1e-3);
  EXPECT_LT(std::abs(mismc.terms()[kLoopX].s), 0.01);
  // The bias learned the push, in volts: -0.5 / b.
  EXPECT_NEAR(mismc.weights(kLoopX)[1], -0.5 / 3.0, 0.01);
}

TEST(Mismc, WeightsStayFiniteAndBoundedOverALongEpisode) {
  const twsb::TwsbPlant plant{twsb::TwsbParameters{}};
  const mismc::MismcFactory factory;
  std::vector<double> gains = default_values(factory.parameters());
  for (const double gamma : {gains[9], 1e-2}) {  // the default, and a rate that hits the bound
    gains[9] = gamma;
    auto c = factory.create(gains, {&plant, kDt});
    auto* m = static_cast<mismc::MismcController*>(c.get());
    double largest = 0.0;
    test::run_closed_loop(plant, *c, test::paper_sine, 60000, kDt, {},
                          [&](long, double, const State&, double va) {
                            ASSERT_TRUE(std::isfinite(va));
                            for (std::size_t q = 0; q < kLoopCount; ++q)
                              for (double w : m->weights(q)) {
                                ASSERT_TRUE(std::isfinite(w));
                                largest = std::max(largest, std::abs(w));
                              }
                          });
    EXPECT_LE(largest, gains[10]) << "gamma " << gamma;
    EXPECT_GT(largest, 1.0) << "gamma " << gamma;  // they did learn something
  }
}

TEST(Mismc, WithoutLearningItIsIsmc) {
  // W starts at [1, 0] in every episode: with gamma = 0 the voltages are ISMC's.
  const twsb::TwsbPlant plant{twsb::TwsbParameters{}};
  std::vector<double> gains = default_values(mismc::mismc_parameters());
  gains[9] = 0.0;
  auto mismc = mismc::MismcFactory().create(gains, {&plant, kDt});
  auto ismc = ismc::IsmcFactory().create(std::span(gains).first(9), {&plant, kDt});
  State s{0.0, 0.0, 0.02, 0.0};
  for (long k = 0; k < 3000; ++k) {
    const double t = k * kDt;
    const double va = mismc->update(t, s, test::unit_step(t));
    ASSERT_EQ(va, ismc->update(t, s, test::unit_step(t))) << "step " << k;
    s = plant.step(s, {va, 0.0}, kDt);
  }
}

TEST(Mismc, DefaultsKeepTheRobotUpOnTheStepAndTheSine) {
  const twsb::TwsbPlant plant{twsb::TwsbParameters{}};
  const mismc::MismcFactory factory;
  for (auto reference : {test::unit_step, test::paper_sine}) {
    auto c = factory.create(default_values(factory.parameters()), {&plant, kDt});
    double worst = 0.0;
    const State end = test::run_closed_loop(plant, *c, reference, 10000, kDt, {},
                                            [&](long, double, const State& s, double) {
                                              worst = std::max(worst, std::abs(s[kTheta]));
                                            });
    EXPECT_TRUE(std::isfinite(end[kTheta]));
    EXPECT_LT(worst, 0.5);
  }
}

TEST(Mismc, FactoryRefusesANegativeLearningRateAndATooSmallWeightBound) {
  const twsb::TwsbPlant plant{twsb::TwsbParameters{}};
  const mismc::MismcFactory factory;
  std::vector<double> gains = default_values(factory.parameters());
  gains[9] = -1e-3;
  EXPECT_THROW(factory.create(gains, {&plant, kDt}), UsageError);
  gains[9] = 1e-3;
  gains[10] = 0.5;  // W = [1, 0] would not fit
  EXPECT_THROW(factory.create(gains, {&plant, kDt}), UsageError);
}

}  // namespace
}  // namespace tuner
