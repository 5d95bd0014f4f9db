// The ismc controller: Eq. 26 on the surface, lambda's cancellation, the defaults on the robot.
#include "ismc.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "closed_loop.hpp"
#include "tuner/error.hpp"
#include "twsb.hpp"

namespace tuner {
namespace {

constexpr double kDt = 1e-3;

// The x loop alone, k = 0 (no switching), exact model: Va is the equivalent control only.
ismc::IsmcController x_loop_ismc(const Plant& model, double l1, double l2) {
  IntegralSlidingModeOptions o;
  o.loops[kLoopX] = {1.7, 0.0, l1, l2};
  o.enabled = {true, false};
  o.dt = kDt;
  return ismc::IsmcController(o, model);
}

// e_ddot = -4 e - 2 e_dot: omega_n = 2, zeta = 0.5, damped frequency sqrt(3).
double eq26_error(double t, double e0, double e_dot0) {
  const double wd = std::sqrt(3.0);
  return std::exp(-t) * (e0 * std::cos(wd * t) + (e_dot0 + e0) / wd * std::sin(wd * t));
}

TEST(Ismc, StepErrorFollowsEq26OnAnExactSingleAxisModel) {
  const test::SingleAxisPlant plant(2.0, 3.0);  // x_dd = -2 x_dot + 3 Va
  ismc::IsmcController c = x_loop_ismc(plant, 4.0, 2.0);
  double worst = 0.0, largest_error_swing = 0.0;
  test::run_closed_loop(plant, c, test::unit_step, 5000, kDt, {},
                        [&](long, double t, const State& s, double) {
                          const double e = 1.0 - s[kX];
                          worst = std::max(worst, std::abs(e - eq26_error(t, 1.0, 0.0)));
                          largest_error_swing = std::max(largest_error_swing, std::abs(e - 1.0));
                          EXPECT_DOUBLE_EQ(c.terms()[kLoopX].switching, 0.0);
                        });
  EXPECT_GT(largest_error_swing,
            1.0);          // it overshoots (zeta = 0.5): the comparison means something
  EXPECT_LT(worst, 2e-3);  // O(dt) from the voltage held over each step
}

TEST(Ismc, SineErrorFollowsEq26SoTheFeedforwardSignIsRight) {
  // x_d = sin t from rest: e(0) = 0, e_dot(0) = 1. A wrong sign on x_d_ddot (the paper's Eq. 28)
  // would add a forced response of amplitude ~0.5 and fail this.
  const test::SingleAxisPlant plant(2.0, 3.0);
  ismc::IsmcController c = x_loop_ismc(plant, 4.0, 2.0);
  auto sine = [](double t) { return Reference{std::sin(t), std::cos(t), -std::sin(t)}; };
  double worst = 0.0;
  test::run_closed_loop(plant, c, sine, 8000, kDt, {}, [&](long, double t, const State& s, double) {
    worst = std::max(worst, std::abs(std::sin(t) - s[kX] - eq26_error(t, 0.0, 1.0)));
  });
  EXPECT_LT(worst, 2e-3);
}

std::vector<double> step_voltages(const std::vector<double>& gains, std::vector<double>* s0_x) {
  const twsb::TwsbPlant plant{twsb::TwsbParameters{}};
  auto c = ismc::IsmcFactory().create(gains, {&plant, kDt});
  auto* ismc = static_cast<ismc::IsmcController*>(c.get());
  std::vector<double> va;
  test::run_closed_loop(plant, *c, test::unit_step, 10000, kDt, {},
                        [&](long, double, const State&, double v) {
                          va.push_back(v);
                          s0_x->push_back(ismc->terms()[kLoopX].s0);
                        });
  return va;
}

TEST(Ismc, LambdaCancelsOutOfTheVoltage) {
  std::vector<double> gains = default_values(ismc::ismc_parameters());
  std::vector<double> s0_a, s0_b;
  const std::vector<double> va_a = step_voltages(gains, &s0_a);
  gains[0] = 0.3;  // lambda_x
  gains[1] = 4.5;  // lambda_theta
  const std::vector<double> va_b = step_voltages(gains, &s0_b);
  ASSERT_EQ(va_a.size(), va_b.size());
  double va_difference = 0.0, s0_difference = 0.0, va_scale = 0.0;
  for (std::size_t k = 0; k < va_a.size(); ++k) {
    va_difference = std::max(va_difference, std::abs(va_a[k] - va_b[k]));
    s0_difference = std::max(s0_difference, std::abs(s0_a[k] - s0_b[k]));
    va_scale = std::max(va_scale, std::abs(va_a[k]));
  }
  EXPECT_GT(va_scale, 1.0);
  EXPECT_LT(va_difference, 1e-8 * va_scale);  // the same voltages, to rounding
  EXPECT_GT(s0_difference, 0.1);              // while s0 (and z) differ
}

// Max |theta| over 10 s of the twsb with the given controller and reference; infinity on a fall.
double max_tilt(const ControllerFactory& factory, const std::vector<double>& gains,
                Reference (*reference)(double), State* end = nullptr) {
  const twsb::TwsbPlant plant{twsb::TwsbParameters{}};
  auto c = factory.create(gains, {&plant, kDt});
  double worst = 0.0;
  const State last = test::run_closed_loop(
      plant, *c, reference, 10000, kDt, {},
      [&](long, double, const State& s, double) { worst = std::max(worst, std::abs(s[kTheta])); });
  if (end) *end = last;
  worst = std::max(worst, std::abs(last[kTheta]));
  return std::isfinite(worst) ? worst : INFINITY;
}

TEST(Ismc, DefaultsKeepTheRobotUpOnTheStepAndTheSine) {
  const ismc::IsmcFactory factory;
  const std::vector<double> gains = default_values(factory.parameters());
  State end{};
  EXPECT_LT(max_tilt(factory, gains, test::unit_step, &end), 0.5);
  EXPECT_NEAR(end[kX], 1.0, 0.02);  // and it got there
  EXPECT_LT(max_tilt(factory, gains, test::paper_sine), 0.5);
}

TEST(Ismc, ThePapersPositiveGainsLetTheRobotFall) {
  // Table 4 (MPSO): lambda 1.2 / 0.8, k 42.7 / 2, l1_x 3, l2_x 1, l_theta 1; phi 0.05. All
  // positive: the linearized summed law is unstable (docs/controllers.md), and so is the robot.
  const std::vector<double> paper{1.2, 0.8, 42.7, 2.0, 3.0, 1.0, 1.0, 1.0, 0.05};
  EXPECT_FALSE(max_tilt(ismc::IsmcFactory(), paper, test::unit_step) < 0.5);
}

TEST(Ismc, FactoryRefusesWhatItCannotRun) {
  const twsb::TwsbPlant plant{twsb::TwsbParameters{}};
  const ismc::IsmcFactory factory;
  std::vector<double> gains = default_values(factory.parameters());
  EXPECT_NO_THROW(factory.create(gains, {&plant, kDt}));
  EXPECT_THROW(factory.create(gains, {nullptr, kDt}), UsageError);
  EXPECT_THROW(factory.create(gains, {&plant, 0.0}), UsageError);
  EXPECT_THROW(factory.create(std::vector<double>(8, 1.0), {&plant, kDt}), UsageError);
  gains[8] = 0.0;  // phi
  EXPECT_THROW(factory.create(gains, {&plant, kDt}), UsageError);
}

}  // namespace
}  // namespace tuner
