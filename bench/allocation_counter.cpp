#include "allocation_counter.hpp"

#include <atomic>
#include <cstdlib>
#include <new>

namespace {
std::atomic<std::size_t> allocations{0};
}  // namespace

namespace tuner::bench {
std::size_t allocation_count() { return allocations.load(std::memory_order_relaxed); }
}  // namespace tuner::bench

// Only the plain form is replaced: libstdc++'s array and nothrow forms call it, and its default
// operator delete releases with std::free, which matches the std::malloc below. The aligned forms
// keep their own matching pair.
void* operator new(std::size_t size) {
  allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
