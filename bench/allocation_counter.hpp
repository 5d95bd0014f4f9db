#pragma once
// Counts the heap allocations of the whole process (tuner_bench replaces the global operator new),
// so a benchmark can show that the episode's inner loop allocates nothing: the count per episode
// stays a small constant (the controller's creation) instead of growing with the 10,000 steps.
#include <cstddef>

namespace tuner::bench {

// Allocations through operator new since the process started (all threads).
std::size_t allocation_count();

}  // namespace tuner::bench
