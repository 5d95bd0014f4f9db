#include "tuner/task_order.hpp"

#include <algorithm>
#include <numeric>

namespace tuner::detail {

std::vector<std::size_t> task_start_order(const SliceTasks& tasks,
                                          std::span<const std::size_t> expected_steps) {
  std::vector<std::size_t> order(tasks.count);
  std::iota(order.begin(), order.end(), std::size_t{0});
  if (expected_steps.size() != (tasks.end - tasks.begin) * tasks.cases) return order;
  std::vector<std::size_t> length(tasks.count, 0);
  for (std::size_t t = 0; t < tasks.count; ++t) {
    const std::size_t group = tasks.first_group + t / tasks.cases, scenario = t % tasks.cases;
    const std::size_t first = std::max(tasks.begin, group * tasks.width);
    const std::size_t last = std::min(tasks.end, (group + 1) * tasks.width);
    for (std::size_t i = first; i < last; ++i)
      length[t] = std::max(length[t], expected_steps[(i - tasks.begin) * tasks.cases + scenario]);
  }
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return length[a] > length[b]; });
  return order;
}

}  // namespace tuner::detail
