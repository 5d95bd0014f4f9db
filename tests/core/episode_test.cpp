// The episode runner: sampling times, zero-order hold, falls and failures, on plants with
// closed-form solutions.
#include "tuner/episode.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include "support/double_integrator.hpp"

namespace tuner {
namespace {

using testing::DoubleIntegrator;
using testing::OpenLoop;

struct Row {
  double t;
  State s;
  double u;
};
class Rows final : public TrajectorySink {
 public:
  void record(double t, const State& s, double u, const Reference&, double) override {
    rows.push_back({t, s, u});
  }
  std::vector<Row> rows;
};

Scenario scenario(double duration, double dt) {
  Scenario s;
  s.name = "test";
  s.duration = duration;
  s.dt = dt;
  s.initial = State(4);    // the test plants' four states, at rest
  s.terminal_limit = 0.5;  // the test plants' fall angle (rad)
  return s;
}

TEST(Episode, RowsAreSampledAtKTimesDtFromZeroToTheDuration) {
  DoubleIntegrator plant;
  OpenLoop controller([](double) { return 0.0; });
  Rows rows;
  const Scenario sc = scenario(1.0, 0.01);
  const EpisodeResult r = run_episode(plant, controller, sc, &rows);
  EXPECT_EQ(r.status, EpisodeStatus::completed);
  EXPECT_EQ(r.steps, 100u);
  ASSERT_EQ(rows.rows.size(), 101u);
  for (std::size_t k = 0; k < rows.rows.size(); ++k)
    EXPECT_EQ(rows.rows[k].t, static_cast<double>(k) * 0.01);  // a product, never a sum
  EXPECT_EQ(rows.rows.back().t, 1.0);
  EXPECT_DOUBLE_EQ(r.end_time, 1.0);
}

TEST(Episode, VoltageIsHeldOverEachStep) {
  // u(t) = t sampled at t_k and held: over a step x gains v h + u_k h^2/2 exactly (RK4 is exact
  // for a double integrator with a constant input), so the end state follows a closed-form sum.
  // A controller whose voltage were interpolated inside the step would miss it by O(h).
  DoubleIntegrator plant;
  OpenLoop controller([](double t) { return t; });
  Rows rows;
  const double h = 0.1;
  const EpisodeResult r = run_episode(plant, controller, scenario(1.0, h), &rows);
  double x = 0.0, v = 0.0;
  for (int k = 0; k < 10; ++k) {
    const double u = k * h;
    x += v * h + 0.5 * u * h * h;
    v += u * h;
    EXPECT_DOUBLE_EQ(rows.rows[k].u, u);
  }
  EXPECT_NEAR(rows.rows.back().s[kX], x, 1e-14);
  EXPECT_NEAR(rows.rows.back().s[kXDot], v, 1e-14);
  // The continuous answer for u = t would be t^3/6 = 0.1667; the held one is smaller.
  EXPECT_LT(x, 1.0 / 6.0 - 0.01);
  EXPECT_EQ(r.status, EpisodeStatus::completed);
}

TEST(Episode, AnUnstableTiltFallsWhenItReachesTheFallAngle) {
  // theta_dd = 100 theta from theta0 = 0.01: theta = 0.01 cosh(10 t) reaches 0.5 at
  // t = acosh(50)/10 = 0.4605 s.
  DoubleIntegrator plant(100.0);
  OpenLoop controller([](double) { return 0.0; });
  Scenario sc = scenario(10.0, 1e-3);
  sc.initial[kTheta] = 0.01;
  const EpisodeResult r = run_episode(plant, controller, sc);
  EXPECT_EQ(r.status, EpisodeStatus::fell);
  EXPECT_NEAR(r.end_time, std::acosh(50.0) / 10.0, 1.5e-3);
  EXPECT_EQ(r.steps, static_cast<std::size_t>(std::llround(r.end_time / 1e-3)));
  EXPECT_GE(r.metrics.max_abs_watched, 0.5);
  EXPECT_LT(r.metrics.max_abs_watched, 0.52);
}

TEST(Episode, ANonFiniteStateIsAFallNotACrash) {
  DoubleIntegrator plant(0.0, 0.0, /*nan_after=*/0.5);
  OpenLoop controller([](double) { return 1.0; });  // x = t^2/2 passes 0.5 at t = 1
  const EpisodeResult r = run_episode(plant, controller, scenario(10.0, 1e-3));
  EXPECT_EQ(r.status, EpisodeStatus::fell);
  EXPECT_NEAR(r.end_time, 1.0, 2e-3);
  EXPECT_TRUE(std::isfinite(r.metrics.ise));
}

TEST(Episode, AThrowingControllerFailsTheEpisodeWithItsMessage) {
  DoubleIntegrator plant;
  OpenLoop controller([](double t) -> double {
    if (t > 0.25) throw std::runtime_error("gain schedule exhausted");
    return 0.0;
  });
  const EpisodeResult r = run_episode(plant, controller, scenario(1.0, 0.01));
  EXPECT_EQ(r.status, EpisodeStatus::failed);
  EXPECT_NE(r.message.find("gain schedule exhausted"), std::string::npos);
  EXPECT_NE(r.message.find("t = 0.26"), std::string::npos);
}

TEST(Episode, ANonFiniteVoltageFailsTheEpisode) {
  DoubleIntegrator plant;
  OpenLoop controller([](double t) { return t > 0.5 ? std::nan("") : 0.0; });
  const EpisodeResult r = run_episode(plant, controller, scenario(1.0, 0.01));
  EXPECT_EQ(r.status, EpisodeStatus::failed);
  EXPECT_NE(r.message.find("non-finite input"), std::string::npos);
}

TEST(Episode, AnInfiniteVoltageFailsEvenWhereThePlantsLimitWouldClampIt) {
  DoubleIntegrator plant(0.0, /*vmax=*/2.0);
  OpenLoop controller(
      [](double t) { return t > 0.5 ? std::numeric_limits<double>::infinity() : 0.0; });
  const EpisodeResult r = run_episode(plant, controller, scenario(1.0, 0.01));
  EXPECT_EQ(r.status, EpisodeStatus::failed);
  EXPECT_NE(r.message.find("non-finite input (inf)"), std::string::npos) << r.message;
}

TEST(Episode, ThePlantsVoltageLimitIsWhatIsAppliedAndRecorded) {
  DoubleIntegrator plant(0.0, /*vmax=*/2.0);
  OpenLoop controller([](double) { return 50.0; });
  Rows rows;
  const EpisodeResult r = run_episode(plant, controller, scenario(1.0, 0.01), &rows);
  EXPECT_DOUBLE_EQ(rows.rows[3].u, 2.0);
  EXPECT_NEAR(rows.rows.back().s[kX], 0.5 * 2.0 * 1.0, 1e-12);  // x = Vmax t^2 / 2
  EXPECT_DOUBLE_EQ(r.metrics.max_abs_u, 2.0);
}

TEST(Episode, StepReferenceErrorIsIntegrated) {
  // A robot that never moves under a 1 m step: e_x = 1 for 2 s, ISE = 2, no settling.
  DoubleIntegrator plant;
  OpenLoop controller([](double) { return 0.0; });
  Scenario sc = scenario(2.0, 1e-3);
  sc.reference.amplitude = 1.0;
  const EpisodeResult r = run_episode(plant, controller, sc);
  EXPECT_NEAR(r.metrics.ise, 2.0, 1e-9);
  EXPECT_FALSE(r.metrics.settling_time.has_value());
}

}  // namespace
}  // namespace tuner
