// Mantegna's Levy steps: sigma_u's known value, symmetry, and the stable law's k^-beta tail.
#include "tuner/swarm/levy.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

namespace tuner::swarm {
namespace {

TEST(Mantegna, SigmaUHasItsKnownValueForBetaOneAndAHalf) {
  // Yang & Deb's and Mantegna's value for beta = 1.5 (0.6966 in the literature), from
  // [Gamma(2.5) sin(0.75 pi) / (Gamma(1.25) 1.5 2^0.25)]^(2/3) evaluated by hand.
  EXPECT_NEAR(mantegna_sigma_u(1.5), 0.6965745, 1e-6);
  // beta = 1: [Gamma(2) sin(pi/2) / (Gamma(1) 1 2^0)]^1 = 1.
  EXPECT_NEAR(mantegna_sigma_u(1.0), 1.0, 1e-12);
}

TEST(Mantegna, StableTailConstantForBetaOneAndAHalf) {
  // (2/pi) Gamma(1.5) sin(0.75 pi) = (2/pi) (sqrt(pi)/2) (sqrt(2)/2) = 1/sqrt(2 pi).
  EXPECT_NEAR(stable_tail_constant(1.5), 1.0 / std::sqrt(2.0 * std::numbers::pi), 1e-12);
}

class MantegnaSample : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    Rng rng(2009);
    const MantegnaSampler sampler(1.5);
    steps_ = new std::vector<double>(kSamples);
    for (double& s : *steps_) s = sampler(rng);
  }
  static void TearDownTestSuite() { delete steps_; }

  static double fraction_beyond(double k) {
    std::size_t count = 0;
    for (double s : *steps_) count += std::abs(s) > k;
    return static_cast<double>(count) / kSamples;
  }

  static constexpr std::size_t kSamples = 2'000'000;
  static std::vector<double>* steps_;
};

std::vector<double>* MantegnaSample::steps_ = nullptr;

TEST_F(MantegnaSample, IsSymmetric) {
  std::size_t positive = 0;
  for (double s : *steps_) positive += s > 0.0;
  // Standard error 0.5 / sqrt(n) = 3.5e-4.
  EXPECT_NEAR(static_cast<double>(positive) / kSamples, 0.5, 2e-3);
  // The quantiles of |step| are the same on both sides: P(step > 3) = P(step < -3).
  std::size_t above = 0, below = 0;
  for (double s : *steps_) {
    above += s > 3.0;
    below += s < -3.0;
  }
  EXPECT_NEAR(static_cast<double>(above) / static_cast<double>(below), 1.0, 0.05);
}

TEST_F(MantegnaSample, TailDecaysLikeKToTheMinusBetaWithTheStableConstant) {
  // Mantegna chose sigma_u so that P(|step| > k) ~ C k^-beta with C = 0.3989 for beta = 1.5,
  // the tail of the unit symmetric stable law. Measured with this seed: k^1.5 P(|step| > k) =
  // 0.3959, 0.4044, 0.4185 at k = 10, 30, 100 (counts 25040, 4922, 837; 798 expected at k = 100).
  // The tolerance is 4 binomial standard errors at k = 100 (1/sqrt(798) = 3.5 %); the slope's is
  // 4 standard errors too (0.015 each).
  const double c = stable_tail_constant(1.5);
  for (double k : {10.0, 30.0, 100.0}) {
    SCOPED_TRACE(k);
    EXPECT_NEAR(fraction_beyond(k) * std::pow(k, 1.5) / c, 1.0, 0.14);
  }
  // The slope on a log-log plot between k = 10 and k = 100 is -beta.
  const double slope = std::log(fraction_beyond(100.0) / fraction_beyond(10.0)) / std::log(10.0);
  EXPECT_NEAR(slope, -1.5, 0.06);
}

TEST_F(MantegnaSample, BodyMatchesTheRatioDistributionIntegratedNumerically) {
  // P(|u| / |v|^(2/3) < 1) = E_v[erf(|v|^(2/3) / (sigma_u sqrt 2))] for v ~ N(0, 1), integrated
  // here by the trapezoid rule, independently of the sampler (0.67101). Measured with this seed:
  // 0.67170; standard error sqrt(p (1 - p) / n) = 3.3e-4, tolerance 6 of them.
  const double sigma_u = mantegna_sigma_u(1.5);
  const int steps = 200000;
  const double low = -10.0, h = 20.0 / steps;
  double integral = 0.0;
  for (int i = 0; i <= steps; ++i) {
    const double v = low + i * h;
    const double f = std::exp(-v * v / 2.0) / std::sqrt(2.0 * std::numbers::pi) *
                     std::erf(std::pow(std::abs(v), 2.0 / 3.0) / (sigma_u * std::sqrt(2.0)));
    integral += (i == 0 || i == steps) ? f / 2.0 : f;
  }
  integral *= h;
  EXPECT_NEAR(integral, 0.67101, 1e-5);
  std::size_t below_one = 0;
  for (double s : *steps_) below_one += std::abs(s) < 1.0;
  EXPECT_NEAR(static_cast<double>(below_one) / kSamples, integral, 2e-3);
}

}  // namespace
}  // namespace tuner::swarm
