// The progress line's time estimate (issue 17, point 4): from simulated steps, not episodes.
#include "progress_line.hpp"

#include <gtest/gtest.h>

namespace tuner::app {
namespace {

TEST(SecondsLeft, ComesFromTheTimePerStepAndTheFullLengthOfTheEvaluationsLeft) {
  // 100 of 1000 evaluations in 2 s, but they fell early: 20000 steps of a full 1000 per
  // evaluation. 900 evaluations x 1000 steps at 1e-4 s a step: 90 s. A time per episode would
  // have said 18 s.
  EXPECT_DOUBLE_EQ(seconds_left(2.0, 20000, 100, 1000, 1000), 90.0);
  // Every candidate up to the end: the same as a time per evaluation.
  EXPECT_DOUBLE_EQ(seconds_left(2.0, 100000, 100, 1000, 1000), 18.0);
}

TEST(SecondsLeft, IsZeroWhenNothingIsLeftOrNothingRanYet) {
  EXPECT_EQ(seconds_left(2.0, 20000, 1000, 1000, 1000), 0.0);
  EXPECT_EQ(seconds_left(0.0, 0, 0, 1000, 1000), 0.0);
  EXPECT_EQ(seconds_left(1.0, 0, 10, 1000, 1000), 0.0);
}

}  // namespace
}  // namespace tuner::app
