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

TEST(Episode, ANonFiniteStateIsItsOwnOutcomeNotAFall) {
  DoubleIntegrator plant(0.0, 0.0, /*nan_after=*/0.5);
  OpenLoop controller([](double) { return 1.0; });  // x = t^2/2 passes 0.5 at t = 1
  const EpisodeResult r = run_episode(plant, controller, scenario(10.0, 1e-3));
  EXPECT_EQ(r.status, EpisodeStatus::non_finite);
  EXPECT_STREQ(to_string(r.status), "non-finite");
  EXPECT_EQ(end_verb(r, plant.shape()), "became non-finite");
  EXPECT_NEAR(r.end_time, 1.0, 2e-3);
  EXPECT_TRUE(std::isfinite(r.metrics.ise));
}

TEST(Episode, ATerminalWindowEndsTheEpisodeAtEitherBoundWithItsCondition) {
  // x = t^2/2 under u = 1 reaches the upper bound 0.125 at t = 0.5 s; under u = -1 the lower
  // bound -0.02 at t = 0.2 s. The windows come after the plant's |theta| condition (index 0).
  DoubleIntegrator plant;
  for (const double u : {1.0, -1.0}) {
    OpenLoop controller([u](double) { return u; });
    Scenario sc = scenario(10.0, 1e-3);
    sc.terminal_bounds = {{kX, -0.02, 1e300, 1}, {kX, -1e300, 0.125, 2}};
    const EpisodeResult r = run_episode(plant, controller, sc);
    EXPECT_EQ(r.status, EpisodeStatus::fell);
    EXPECT_EQ(r.ended_by, u > 0 ? 2u : 1u);
    EXPECT_NEAR(r.end_time, u > 0 ? 0.5 : 0.2, 1.5e-3);
  }
}

TEST(Episode, AnEmptyInitialStateStartsAtTheOperatingPoint) {
  // The double integrator rests anywhere: started from a shape whose operating point is
  // x = 0.3 it stays there under u = 0.
  class Shifted final : public Plant {
   public:
    Shifted() {
      shape_ = testing::shared_position_tilt_shape();
      shape_.operating_point[kX] = 0.3;
    }
    const PlantShape& shape() const override { return shape_; }
    State derivative(const State& s, const PlantInput& in) const override {
      return inner_.derivative(s, in);
    }
    double disturbance(double) const override { return 0.0; }
    double limit_input(double v) const override { return v; }

   private:
    DoubleIntegrator inner_;
    PlantShape shape_;
  } plant;
  OpenLoop controller([](double) { return 0.0; });
  Rows rows;
  Scenario sc = scenario(0.1, 1e-2);
  sc.initial = State();
  run_episode(plant, controller, sc, &rows);
  ASSERT_FALSE(rows.rows.empty());
  EXPECT_EQ(rows.rows.front().s[kX], 0.3);
  EXPECT_EQ(rows.rows.back().s[kX], 0.3);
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
