// The integral sliding-mode law shared by ismc and mismc (control/include/tuner/sliding_mode.hpp).
#include "tuner/sliding_mode.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "closed_loop.hpp"
#include "support/bits.hpp"
#include "tuner/error.hpp"
#include "twsb.hpp"

namespace tuner {
namespace {

IntegralSlidingModeOptions x_loop_only(double lambda, double k, double l1, double l2, double phi) {
  IntegralSlidingModeOptions o;
  o.loops[kLoopX] = {lambda, k, l1, l2};
  o.loops[kLoopTheta] = {0.0, 0.0, 0.0, 0.0};
  o.enabled = {true, false};
  o.phi = phi;
  o.dt = 1e-3;
  return o;
}

TEST(SlidingMode, SlidingVariablesStartAtZeroWhateverTheInitialError) {
  const twsb::TwsbPlant model{twsb::TwsbParameters{}};
  IntegralSlidingMode law(sliding_mode_options(default_values(sliding_mode_parameters()), 1e-3));
  const State s{0.2, 0.1, 0.05, -0.3};
  const Reference ref{1.0, 0.5, 0.0};
  const SlidingTerms& t = law.update(s, ref, model.affine(s, 0.0));
  for (std::size_t q = 0; q < kLoopCount; ++q) {
    EXPECT_EQ(t[q].s, 0.0) << "loop " << q;
    EXPECT_EQ(t[q].switching, 0.0) << "loop " << q;
    EXPECT_NE(t[q].s0, 0.0) << "loop " << q;  // the error is not zero: z(0) = -s0(0) cancels it
  }
  EXPECT_DOUBLE_EQ(t[kLoopX].error, 0.8);
  EXPECT_DOUBLE_EQ(t[kLoopX].error_rate, 0.4);
  EXPECT_DOUBLE_EQ(t[kLoopTheta].error, -0.05);
  EXPECT_DOUBLE_EQ(t[kLoopTheta].error_rate, 0.3);
}

TEST(SlidingMode, ConstantErrorMakesSGrowAsTheIntegralOfL1TimesE) {
  // e = 1, e_dot = 0 held: s(t) = integral of l1 e = l1 t, whatever lambda and l2.
  const test::SingleAxisPlant model(0.0, 1.0);
  IntegralSlidingMode law(x_loop_only(3.0, 0.0, 2.0, 5.0, 1.0));
  const State at_rest{};
  const Reference one{1.0, 0.0, 0.0};
  for (int k = 0; k <= 500; ++k) law.update(at_rest, one, model.affine(at_rest, 0.0));
  EXPECT_NEAR(law.terms()[kLoopX].s, 2.0 * 0.5, 1e-12);
}

TEST(SlidingMode, SwitchingTermIsSaturatedOutsideTheBoundaryLayer) {
  const SlidingLoopGains g{1.0, 4.0, 0.0, 0.0};
  const LoopError e{0.0, 0.0, 0.0};
  // s = z here: inside the layer sat is linear, outside it is +-1; divided by b = 2.
  EXPECT_DOUBLE_EQ(sliding_loop_terms(g, 0.1, e, 0.05, 0.0, 2.0).switching, 4.0 / 2.0 * 0.5);
  EXPECT_DOUBLE_EQ(sliding_loop_terms(g, 0.1, e, 3.0, 0.0, 2.0).switching, 2.0);
  EXPECT_DOUBLE_EQ(sliding_loop_terms(g, 0.1, e, -3.0, 0.0, -2.0).switching, 2.0);
}

TEST(SlidingMode, EquivalentControlCancelsTheDriftAndAddsTheErrorDynamics) {
  const SlidingLoopGains g{1.0, 0.0, 3.0, 2.0};
  const LoopError e{0.5, -0.25, 1.5};  // e, e_dot, q_d_ddot
  // (q_d_ddot - f + l1 e + l2 e_dot) / b = (1.5 - 0.7 + 1.5 - 0.5) / 4
  EXPECT_DOUBLE_EQ(sliding_loop_terms(g, 0.1, e, 0.0, 0.7, 4.0).equivalent, 1.8 / 4.0);
}

TEST(SlidingMode, InputGainNearZeroIsAnError) {
  // The single-axis plant has b_theta = 0: with the theta loop on, the law would divide by 0.
  const test::SingleAxisPlant model(0.0, 1.0);
  IntegralSlidingModeOptions both = x_loop_only(1.0, 1.0, 1.0, 1.0, 0.1);
  both.enabled = {true, true};
  IntegralSlidingMode law(both);
  const State s(4);
  EXPECT_THROW(law.update(s, {}, model.affine(s, 0.0)), RunError);

  IntegralSlidingMode x_only(x_loop_only(1.0, 1.0, 1.0, 1.0, 0.1));
  EXPECT_NO_THROW(x_only.update(s, {}, model.affine(s, 0.0)));
  EXPECT_TRUE(std::isfinite(x_only.ismc_voltage()));
}

TEST(SlidingMode, IsmcVoltageIsTheSumOfTheEnabledLoopsTermsOfTheLastUpdate) {
  // update() sums the voltage as it goes; it must be what the terms it returns add up to, in loop
  // order, to the bit, at every step (and only over the enabled loops).
  const twsb::TwsbPlant robot{twsb::TwsbParameters{}};
  IntegralSlidingModeOptions both = sliding_mode_options(
      std::vector<double>{1.0, 1.0, 0.77, 36.4, -8.9, -9.4, 3.5, 1.9, 0.98}, 1e-3);
  IntegralSlidingModeOptions x_only = both;
  x_only.enabled = {true, false};
  for (const IntegralSlidingModeOptions& options : {both, x_only}) {
    IntegralSlidingMode law(options);
    const Reference ref{1.0, 0.0, 0.0};
    for (const State& s :
         {State{0.0, 0.0, 0.0, 0.0}, State{0.3, 0.4, 0.05, -0.2}, State{0.9, -0.1, -0.02, 0.3}}) {
      const SlidingTerms& t = law.update(s, ref, robot.affine(s, 0.0));
      double expected = 0.0;
      for (std::size_t q = 0; q < kLoopCount; ++q)
        if (options.enabled[q]) expected += t[q].equivalent + t[q].switching;
      EXPECT_EQ(law.ismc_voltage(), expected);
      EXPECT_NE(law.ismc_voltage(), 0.0);
    }
  }
}

TEST(SlidingMode, UpdateIsmcVoltageIsUpdateThenIsmcVoltageStepForStep) {
  // Two laws, one driven by update() + ismc_voltage(), one by update_ismc_voltage(), along the
  // same states: the same voltage to the bit, the same terms, and so the same integrators (a
  // step of one that skipped z's update would show in the next step's s).
  const twsb::TwsbPlant robot{twsb::TwsbParameters{}};
  const IntegralSlidingModeOptions options = sliding_mode_options(
      std::vector<double>{1.0, 1.0, 0.77, 36.4, -8.9, -9.4, 3.5, 1.9, 0.98}, 1e-3);
  IntegralSlidingMode two_calls(options), one_call(options);
  const Reference ref{1.0, 0.0, 0.0};
  for (const State& s : {State{0.0, 0.0, 0.0, 0.0}, State{0.3, 0.4, 0.05, -0.2},
                         State{0.9, -0.1, -0.02, 0.3}, State{1.1, 0.0, 0.01, 0.0}}) {
    const AffineModel model = robot.affine(s, 0.0);
    two_calls.update(s, ref, model);
    const double va = one_call.update_ismc_voltage(s, ref, model);
    EXPECT_EQ(test_support::bits_of(va), test_support::bits_of(two_calls.ismc_voltage()));
    EXPECT_EQ(test_support::bits_of(one_call.ismc_voltage()), test_support::bits_of(va));
    for (std::size_t q = 0; q < kLoopCount; ++q) {
      EXPECT_EQ(test_support::bits_of(one_call.terms()[q].s),
                test_support::bits_of(two_calls.terms()[q].s));
      EXPECT_EQ(test_support::bits_of(one_call.terms()[q].z),
                test_support::bits_of(two_calls.terms()[q].z));
    }
    EXPECT_NE(va, 0.0);
  }
}

TEST(SlidingMode, OptionsRefuseWhatTheLawCannotRunWith) {
  IntegralSlidingModeOptions o;
  std::string why;
  EXPECT_TRUE(o.is_valid(&why)) << why;
  o.phi = 0.0;
  EXPECT_FALSE(o.is_valid(&why));
  EXPECT_NE(why.find("phi"), std::string::npos);
  o.phi = 0.1;
  o.dt = -1.0;
  EXPECT_FALSE(o.is_valid());
  o.dt = 1e-3;
  o.enabled = {false, false};
  EXPECT_FALSE(o.is_valid());
  EXPECT_THROW(IntegralSlidingMode{o}, UsageError);
  EXPECT_THROW(sliding_mode_options(std::vector<double>(8, 1.0), 1e-3), UsageError);
}

TEST(SlidingMode, ParametersAreInThePaperOrderWithSignedBoxes) {
  const ParameterList p = sliding_mode_parameters();
  const std::vector<std::string> names{"lambda_x", "lambda_theta", "k_x",      "k_theta", "l1_x",
                                       "l2_x",     "l1_theta",     "l2_theta", "phi"};
  ASSERT_EQ(p.size(), names.size());
  for (std::size_t i = 0; i < names.size(); ++i) {
    EXPECT_EQ(p[i].name, names[i]);
    EXPECT_LE(p[i].lower, p[i].default_value);
    EXPECT_GE(p[i].upper, p[i].default_value);
  }
  for (std::size_t i = 2; i < 8; ++i) EXPECT_LT(p[i].lower, 0.0) << p[i].name;  // free signs
  EXPECT_GT(p[8].lower, 0.0);                                                   // phi > 0
}

}  // namespace
}  // namespace tuner
