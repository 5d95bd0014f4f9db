// The metrics against signals whose integrals, settling times and overshoots are known.
#include "tuner/metrics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace tuner {
namespace {

constexpr double kDt = 1e-3;
constexpr std::size_t kSteps = 10000;  // 10 s

template <class E, class X>
EpisodeMetrics run(MetricsAccumulator acc, E error, X position, double u = 0.0) {
  for (std::size_t k = 0; k < kSteps; ++k) {
    const double t = k * kDt;
    acc.add(t, kDt, error(t), position(t), 0.0, u);
  }
  const double t_end = kSteps * kDt;
  acc.finish(t_end, error(t_end), position(t_end), 0.0);
  return acc.metrics();
}

TEST(Metrics, ConstantErrorIntegratesExactly) {
  const auto m = run(
      {std::nullopt, std::nullopt}, [](double) { return -0.5; }, [](double) { return 0.0; });
  EXPECT_NEAR(m.ise, 2.5, 1e-12);   // 0.25 * 10
  EXPECT_NEAR(m.iae, 5.0, 1e-12);   // 0.5 * 10
  EXPECT_NEAR(m.itae, 25.0, 1e-9);  // 0.5 * 10^2 / 2: the trapezoid is exact on t
  EXPECT_DOUBLE_EQ(m.final_abs_error, 0.5);
  EXPECT_FALSE(m.settling_time.has_value());  // no step reference
  EXPECT_FALSE(m.overshoot.has_value());
}

TEST(Metrics, RampErrorMatchesItsIntegralToTrapezoidAccuracy) {
  const auto m = run(
      {std::nullopt, std::nullopt}, [](double t) { return t; }, [](double) { return 0.0; });
  // ISE = T^3/3; the trapezoid's error is h^2/12 * (f'(T) - f'(0)) = 1e-6/12 * 20 = 1.7e-6.
  EXPECT_NEAR(m.ise, 1000.0 / 3.0, 2e-6);
  EXPECT_GT(std::abs(m.ise - 1000.0 / 3.0), 1e-7);  // and it is a trapezoid, not exact
  EXPECT_NEAR(m.iae, 50.0, 1e-9);
  EXPECT_NEAR(m.itae, 1000.0 / 3.0, 2e-6);
}

TEST(Metrics, HeldVoltageIsIntegratedExactlyAndItsVariationCounted) {
  MetricsAccumulator acc(std::nullopt, std::nullopt);
  double effort = 0.0, variation = 0.0;
  for (std::size_t k = 0; k < 100; ++k) {
    const double u = (k % 2 == 0) ? 3.0 : -1.0;  // chattering between 3 and -1
    acc.add(k * kDt, kDt, 0.0, 0.0, 0.0, u);
    effort += u * u * kDt;
    if (k > 0) variation += 4.0;
  }
  acc.finish(100 * kDt, 0.0, 0.0, 0.0);
  EXPECT_NEAR(acc.metrics().control_effort, 0.5 * (9.0 + 1.0) * 0.1, 1e-12);
  EXPECT_NEAR(acc.metrics().control_effort, effort, 1e-12);
  EXPECT_DOUBLE_EQ(acc.metrics().total_variation_u, 99 * 4.0);
  EXPECT_DOUBLE_EQ(acc.metrics().max_abs_u, 3.0);
}

TEST(Metrics, FirstOrderStepSettlesAtTauLn50) {
  const double tau = 0.8;
  const auto x = [&](double t) { return 1.0 - std::exp(-t / tau); };
  const auto m = run(
      {1.0, 1.0}, [&](double t) { return 1.0 - x(t); }, x);
  ASSERT_TRUE(m.settling_time.has_value());
  EXPECT_NEAR(*m.settling_time, tau * std::log(50.0), kDt);
  EXPECT_NEAR(*m.overshoot, 0.0, 1e-12);  // monotone: no overshoot
}

TEST(Metrics, UnderdampedStepOvershootMatchesTheSecondOrderFormula) {
  const double zeta = 0.3, wn = 4.0, wd = wn * std::sqrt(1 - zeta * zeta);
  const auto x = [&](double t) {
    return 1.0 - std::exp(-zeta * wn * t) *
                     (std::cos(wd * t) + zeta / std::sqrt(1 - zeta * zeta) * std::sin(wd * t));
  };
  const auto m = run(
      {1.0, 1.0}, [&](double t) { return 1.0 - x(t); }, x);
  const double expected = 100.0 * std::exp(-zeta * std::numbers::pi / std::sqrt(1 - zeta * zeta));
  ASSERT_TRUE(m.overshoot.has_value());
  EXPECT_NEAR(*m.overshoot, expected, 0.01);  // 37.23 %, sampled at 1 ms
  // The envelope bound exp(-zeta wn t)/sqrt(1-zeta^2) <= 0.02 gives an upper bound on t_s.
  ASSERT_TRUE(m.settling_time.has_value());
  EXPECT_LT(*m.settling_time, std::log(50.0 / std::sqrt(1 - zeta * zeta)) / (zeta * wn));
  EXPECT_GT(*m.settling_time, 2.0);
}

TEST(Metrics, AStepThatNeverArrivesHasNoSettlingTime) {
  const auto m = run(
      {1.0, 1.0}, [](double) { return 1.0; }, [](double) { return 0.0; });
  EXPECT_FALSE(m.settling_time.has_value());
}

TEST(Metrics, ANegativeStepMeasuresOvershootBelowTheTarget) {
  // From 0 to -2, undershooting to -2.5 at one instant: 25 % overshoot.
  const auto x = [](double t) { return std::abs(t - 5.0) < 1e-9 ? -2.5 : -2.0; };
  const auto m = run(
      {-2.0, -2.0}, [&](double t) { return -2.0 - x(t); }, x);
  EXPECT_NEAR(*m.overshoot, 25.0, 1e-9);
}

// The tail of a 10-s run: from 8 s, band 0.02 (2 % of a unit step).
TailWindow ten_second_tail() { return {8.0, kSteps * kDt, 0.02}; }

TEST(Metrics, ADampedStepSettlesAndItsTailErrorIsBelowTheEnvelope) {
  const double zeta = 0.3, wn = 4.0, wd = wn * std::sqrt(1 - zeta * zeta);
  const double root = std::sqrt(1 - zeta * zeta);
  const auto x = [&](double t) {
    return 1.0 - std::exp(-zeta * wn * t) * (std::cos(wd * t) + zeta / root * std::sin(wd * t));
  };
  const auto m = run(
      {1.0, 1.0, ten_second_tail()}, [&](double t) { return 1.0 - x(t); }, x);
  // |e| <= exp(-zeta wn t) / sqrt(1 - zeta^2): at 8 s, 7.2e-5; and not 0 (still ringing).
  EXPECT_LE(m.tail_abs_error, std::exp(-zeta * wn * 8.0) / root);
  EXPECT_GT(m.tail_abs_error, 0.1 * std::exp(-zeta * wn * 8.0) / root);
  EXPECT_EQ(m.settled, 1.0);
}

TEST(Metrics, AKickInTheTailUnsettlesAndIsTheTailError) {
  // Settled at the target but for 0.05 off at 9.5 s: inside the tail, outside the band.
  const auto x = [](double t) { return std::abs(t - 9.5) < 1e-9 ? 1.05 : 1.0; };
  const auto m = run(
      {1.0, 1.0, ten_second_tail()}, [&](double t) { return 1.0 - x(t); }, x);
  EXPECT_NEAR(m.tail_abs_error, 0.05, 1e-12);
  EXPECT_EQ(m.settled, 0.0);
  // The same kick before the tail (at 7.5 s) leaves it settled, with no tail error.
  const auto early = [](double t) { return std::abs(t - 7.5) < 1e-9 ? 1.05 : 1.0; };
  const auto m2 = run(
      {1.0, 1.0, ten_second_tail()}, [&](double t) { return 1.0 - early(t); }, early);
  EXPECT_EQ(m2.tail_abs_error, 0.0);
  EXPECT_EQ(m2.settled, 1.0);
}

TEST(Metrics, AGrowingErrorPeaksInTheTailAtTheEnd) {
  const auto e = [](double t) { return 1e-3 * std::exp(0.5 * t); };
  const auto m =
      run({std::nullopt, std::nullopt, ten_second_tail()}, e, [](double) { return 0.0; });
  EXPECT_NEAR(m.tail_abs_error, 1e-3 * std::exp(5.0), 1e-12);
  EXPECT_EQ(m.settled, 0.0);
}

TEST(Metrics, ASineTrackedWithASteadyErrorIsSettledAndAGrowingOneIsNot) {
  // Windows [6, 8) and [8, 10] of a 4-s period: each holds a peak of |sin|.
  const TailWindow periodic{8.0, kSteps * kDt, 0.01, true};
  const auto zero = [](double) { return 0.0; };
  const auto steady = [](double t) { return 0.3 * std::sin(std::numbers::pi / 2 * t); };
  const auto m = run({std::nullopt, std::nullopt, periodic}, steady, zero);
  EXPECT_NEAR(m.tail_abs_error, 0.3, 1e-9);
  EXPECT_EQ(m.settled, 1.0);  // 0.3 over both windows: no longer growing
  // Its amplitude growing with t: 0.21 before the tail, 0.27 in it, more than 0.01 above.
  const auto growing = [&](double t) { return t / 10.0 * steady(t); };
  EXPECT_EQ(run({std::nullopt, std::nullopt, periodic}, growing, zero).settled, 0.0);
  // The same steady error judged as a step's: outside the band, not settled.
  EXPECT_EQ(run({std::nullopt, std::nullopt, ten_second_tail()}, steady, zero).settled, 0.0);
}

TEST(Metrics, AnEpisodeThatEndsEarlyIsNotSettled) {
  // In the band from the start, but the samples stop at 9 s of a 10-s episode (a fall).
  MetricsAccumulator acc(1.0, 1.0, ten_second_tail());
  for (std::size_t k = 0; k < 9000; ++k) acc.add(k * kDt, kDt, 0.0, 1.0, 0.0, 0.0);
  acc.finish(9000 * kDt, 0.0, 1.0, 0.0);
  EXPECT_EQ(acc.metrics().settled, 0.0);
  // Without a tail window nothing is ever settled, and the tail error is the last one.
  const auto m = run(
      {1.0, 1.0}, [](double) { return 0.25; }, [](double) { return 0.75; });
  EXPECT_EQ(m.settled, 0.0);
  EXPECT_EQ(m.tail_abs_error, 0.25);
}

}  // namespace
}  // namespace tuner
