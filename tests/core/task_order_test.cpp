// The start order of a slice's tasks: longest expected first, ties and missing forecasts in task
// order, a lane group as long as its longest lane.
#include "tuner/task_order.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace tuner::detail {
namespace {

using Order = std::vector<std::size_t>;

TEST(TaskStartOrder, StartsTheLongestEpisodeFirstAndKeepsTiesInTaskOrder) {
  const SliceTasks tasks{0, 5, 1, 1, 0, 5};
  const std::vector<std::size_t> steps{5, 50, 20, 50, 0};
  EXPECT_EQ(task_start_order(tasks, steps), (Order{1, 3, 2, 0, 4}));
}

TEST(TaskStartOrder, KeepsTaskOrderWithoutAForecastOfTheSliceSize) {
  const SliceTasks tasks{0, 4, 1, 1, 0, 4};
  EXPECT_EQ(task_start_order(tasks, {}), (Order{0, 1, 2, 3}));
  const std::vector<std::size_t> other_batch{9, 8, 7, 6, 5};  // a batch of another size
  EXPECT_EQ(task_start_order(tasks, other_batch), (Order{0, 1, 2, 3}));
}

// 20 candidates in groups of 8 (the last one of 4) and 2 scenarios: task t is group t / 2 in
// scenario t % 2, as long as the longest of its lanes there.
TEST(TaskStartOrder, TimesALaneGroupByItsLongestLaneInEachScenario) {
  const SliceTasks tasks{0, 20, 2, 8, 0, 6};
  std::vector<std::size_t> steps(40, 10);
  steps[(3 * 2) + 1] = 900;   // candidate 3, scenario 1: group 0's task 1
  steps[(17 * 2) + 0] = 500;  // candidate 17, scenario 0: the partial group 2's task 4
  steps[(9 * 2) + 0] = 40;    // candidate 9, scenario 0: group 1's task 2
  EXPECT_EQ(task_start_order(tasks, steps), (Order{1, 4, 2, 0, 3, 5}));
}

// A slice that begins at group 1 (candidates [8, 20) of the batch): its forecast is in the
// slice's own layout, and its tasks count from its first group.
TEST(TaskStartOrder, ReadsASliceForecastFromTheSlicesFirstCandidate) {
  const SliceTasks tasks{8, 20, 1, 8, 1, 2};
  std::vector<std::size_t> steps(12, 10);
  steps[19 - 8] = 300;  // candidate 19: the slice's second group
  EXPECT_EQ(task_start_order(tasks, steps), (Order{1, 0}));
}

}  // namespace
}  // namespace tuner::detail
