// Eqs. 42-45 of the paper at t = 1, T/2 and T, against values computed by hand (T = 20).
#include "tuner/swarm/schedule.hpp"

#include <gtest/gtest.h>

#include "benchmark_functions.hpp"
#include "mpso/mpso.hpp"

namespace tuner::swarm {
namespace {

struct ScheduleRow {
  std::size_t t;
  double w, c, r;
};

// exp(-0.05^2) = 0.9975031, exp(-0.5^2) = 0.7788008, exp(-1) = 0.3678794.
constexpr ScheduleRow kRows[] = {
    {1, 0.8987516, 1.0024969, 0.9975031},
    {10, 0.7894004, 1.2211992, 0.7788008},
    {20, 0.5839397, 1.6321206, 0.3678794},
};

TEST(MpsoSchedule, FollowsEquations42To45) {
  for (const ScheduleRow& row : kRows) {
    SCOPED_TRACE(row.t);
    const double sp = progress(row.t, 20);
    EXPECT_DOUBLE_EQ(sp, static_cast<double>(row.t) / 20.0);
    EXPECT_NEAR(exponential_inertia(0.9, 0.4, sp), row.w, 1e-7);
    EXPECT_NEAR(mpso_acceleration(sp), row.c, 1e-7);
    EXPECT_NEAR(mpso_attraction(sp), row.r, 1e-7);
  }
}

TEST(MpsoSchedule, TheOptimizerUsesThemAtEachIteration) {
  const optimizers::MpsoFactory factory;
  const auto created = factory.create({optimizers::testing::cube(2, -1, 1), 5, 20, 1, {}});
  const auto& mpso = dynamic_cast<const optimizers::Mpso&>(*created);
  for (const ScheduleRow& row : kRows) {
    SCOPED_TRACE(row.t);
    const VelocityRule rule = mpso.velocity_rule(row.t);
    EXPECT_NEAR(rule.inertia, row.w, 1e-7);
    EXPECT_NEAR(rule.cognitive, row.c, 1e-7);
    EXPECT_NEAR(rule.social, row.c, 1e-7);
    ASSERT_TRUE(rule.attraction.has_value());
    EXPECT_NEAR(*rule.attraction, row.r, 1e-7);
  }
}

TEST(LinearInertia, FallsFromMaxToMin) {
  EXPECT_DOUBLE_EQ(linear_inertia(0.9, 0.4, 0.0), 0.9);
  EXPECT_DOUBLE_EQ(linear_inertia(0.9, 0.4, 0.5), 0.65);
  EXPECT_DOUBLE_EQ(linear_inertia(0.9, 0.4, 1.0), 0.4);
}

}  // namespace
}  // namespace tuner::swarm
