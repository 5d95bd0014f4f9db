// The one bound handling: clamp to the box, zero the velocity component that hit a bound.
#include "tuner/swarm/bounds.hpp"

#include <gtest/gtest.h>

#include <limits>
#include <vector>

#include "tuner/error.hpp"

namespace tuner::swarm {
namespace {

TEST(Bounds, ClampsThePositionAndStopsTheVelocityOnlyWhereItHitABound) {
  const Box box{{-1.0, -1.0, -1.0}, {1.0, 1.0, 1.0}};
  std::vector<double> x{-2.5, 0.5, 3.0};
  std::vector<double> v{-0.7, 0.2, 0.9};
  clamp_to_box(box, x, v);
  EXPECT_EQ(x, (std::vector<double>{-1.0, 0.5, 1.0}));
  EXPECT_EQ(v, (std::vector<double>{0.0, 0.2, 0.0}));
}

TEST(Bounds, ClampWithoutVelocitySaysWhetherItMovedThePoint) {
  const Box box{{0.0, 5.0}, {1.0, 6.0}};
  std::vector<double> inside{0.5, 5.5};
  EXPECT_FALSE(clamp_to_box(box, inside));
  EXPECT_EQ(inside, (std::vector<double>{0.5, 5.5}));
  std::vector<double> outside{0.5, 7.0};
  EXPECT_TRUE(clamp_to_box(box, outside));
  EXPECT_EQ(outside, (std::vector<double>{0.5, 6.0}));
}

TEST(Bounds, UniformSamplesFillTheBox) {
  const Box box{{-3.0, 10.0}, {-1.0, 10.001}};
  Rng rng(8);
  std::vector<double> x(2);
  double sum0 = 0.0;
  for (int i = 0; i < 10000; ++i) {
    sample_uniform(box, rng, x);
    ASSERT_GE(x[0], -3.0);
    ASSERT_LT(x[0], -1.0);
    ASSERT_GE(x[1], 10.0);
    ASSERT_LE(x[1], 10.001);
    sum0 += x[0];
  }
  EXPECT_NEAR(sum0 / 10000, -2.0, 0.03);  // standard error 2 / sqrt(12 n) = 0.006
}

TEST(Bounds, RefusesABoxThatIsNotOne) {
  EXPECT_THROW(check_box({{}, {}}, "x"), UsageError);
  EXPECT_THROW(check_box({{0.0, 0.0}, {1.0}}, "x"), UsageError);
  EXPECT_THROW(check_box({{0.0}, {std::numeric_limits<double>::infinity()}}, "x"), UsageError);
  EXPECT_NO_THROW(check_box({{0.0, 2.0}, {1.0, 2.0}}, "x"));  // a fixed dimension is allowed
}

}  // namespace
}  // namespace tuner::swarm
