// How rank 0 deals an arranged batch to its slices (deal_slices): every candidate once, each slice
// longest first, and the slices' forecast work balanced, where contiguous slices would give the
// first one all the long episodes. No launcher needed: the deal is arithmetic on the forecast.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstddef>
#include <numeric>
#include <vector>

#include "tuner/mpi/mpi_evaluator.hpp"

namespace tuner::mpi {
namespace {

// A swarm of 30 arranged longest first: 10 whole episodes (10,000 steps), then falls.
std::vector<std::size_t> arranged_forecast() {
  std::vector<std::size_t> steps(30);
  for (std::size_t k = 0; k < steps.size(); ++k) steps[k] = k < 10 ? 10000 : 3000 - 100 * k;
  return steps;
}

std::size_t slice_work(const std::vector<std::size_t>& steps, const std::vector<std::size_t>& dealt,
                       std::size_t begin, std::size_t end) {
  std::size_t work = 0;
  for (std::size_t k = begin; k < std::min(end, dealt.size()); ++k) work += steps[dealt[k]];
  return work;
}

TEST(SliceDeal, EveryCandidateOnceEachSliceLongestFirstAndTheWorkBalanced) {
  const std::vector<std::size_t> steps = arranged_forecast();
  const std::size_t size = 16;  // slice_size(30, 2)
  ASSERT_EQ(slice_size(steps.size(), 2), size);
  const std::vector<std::size_t> dealt = deal_slices(steps, 1, steps.size(), size);
  ASSERT_EQ(dealt.size(), steps.size());
  std::vector<std::size_t> sorted = dealt;
  std::ranges::sort(sorted);
  std::vector<std::size_t> rows(steps.size());
  std::iota(rows.begin(), rows.end(), std::size_t{0});
  EXPECT_EQ(sorted, rows);  // a permutation
  for (std::size_t k = 1; k < dealt.size(); ++k)
    if (k % size != 0) EXPECT_GE(steps[dealt[k - 1]], steps[dealt[k]]) << "position " << k;
  const std::size_t first = slice_work(steps, dealt, 0, size);
  const std::size_t second = slice_work(steps, dealt, size, 2 * size);
  const std::size_t total = std::accumulate(steps.begin(), steps.end(), std::size_t{0});
  EXPECT_EQ(first + second, total);
  // Contiguous slices: the first holds all ten whole episodes (about 113,000 of 140,000 steps);
  // dealt, the two differ by less than the longest episode.
  EXPECT_GT(slice_work(steps, rows, 0, size), 3 * slice_work(steps, rows, size, 2 * size));
  EXPECT_LT(std::max(first, second) - std::min(first, second), 10000U);
}

TEST(SliceDeal, ScenariosCountTogetherAndNoDealWithoutAForecastOrASecondSlice) {
  // Two scenarios per candidate: a candidate's work is the sum of its two forecasts.
  const std::vector<std::size_t> two_cases = {9000, 9000, 8000, 8000, 10, 10, 10, 10, 5, 5};
  const std::vector<std::size_t> dealt = deal_slices(two_cases, 2, 5, 3);
  ASSERT_EQ(dealt.size(), 5U);
  EXPECT_EQ(dealt[0], 0U);                          // the longest opens the first slice,
  EXPECT_EQ(dealt[3], 1U);                          // the second longest the second
  EXPECT_TRUE(deal_slices({}, 1, 30, 16).empty());  // no forecast
  EXPECT_TRUE(deal_slices(arranged_forecast(), 1, 30, 32).empty());           // one slice
  EXPECT_TRUE(deal_slices(std::vector<std::size_t>(29), 1, 30, 16).empty());  // a short forecast
}

}  // namespace
}  // namespace tuner::mpi
