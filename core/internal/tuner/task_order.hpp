#pragma once
// The order in which a slice's tasks start. Scheduling only: every task still writes its own
// episode slots, so the order changes when a result is ready, never what it is.
#include <cstddef>
#include <span>
#include <vector>

#include "tuner/export.hpp"

namespace tuner::detail {

// The tasks of a slice: one per (group, scenario) pair, task t being group first_group + t / cases
// (candidates [g * width, (g + 1) * width) cut to [begin, end)) in scenario t % cases.
struct SliceTasks {
  std::size_t begin = 0, end = 0;  // candidates of the batch
  std::size_t cases = 1;           // scenarios
  std::size_t width = 1;           // candidates per group
  std::size_t first_group = 0;     // begin / width
  std::size_t count = 0;           // tasks
};

// The order to start `tasks` in: the longest expected first, ties in task order, so that on a
// few cores the long tasks do not start last and leave the other cores idle at the end (with
// four lane groups on two threads, or a batch whose last episode is the one that stays up).
// expected_steps[(i - begin) * cases + j] is candidate i's expected steps in scenario j, e.g.
// what the candidate in the same slot took in the previous batch; a lane group is as long as its
// longest lane. With no forecast (an empty span, or one of another size) the task order itself.
TUNER_CORE_EXPORT std::vector<std::size_t> task_start_order(
    const SliceTasks& tasks, std::span<const std::size_t> expected_steps);

}  // namespace tuner::detail
