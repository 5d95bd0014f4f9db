#include "live_temporaries.hpp"

#include <unistd.h>

#include <atomic>
#include <climits>
#include <cstring>

namespace tuner::app {

namespace {

// A slot is free, being filled in (its path not yet whole: the handler skips it), or live.
enum : int { kFree = 0, kFilling = 1, kLive = 2 };
static_assert(std::atomic<int>::is_always_lock_free, "the signal handler reads these atomics");

struct Slot {
  std::atomic<int> state{kFree};
  char path[PATH_MAX] = {};
};

// A run has at most a few outputs open at once (simulate: trajectory and summary; tune: report
// and checkpoint).
Slot g_slots[8];

}  // namespace

int add_live_temporary(const std::string& path) {
  if (path.size() >= PATH_MAX) return -1;
  for (int i = 0; i < static_cast<int>(std::size(g_slots)); ++i) {
    int expected = kFree;
    if (!g_slots[i].state.compare_exchange_strong(expected, kFilling)) continue;
    std::memcpy(g_slots[i].path, path.c_str(), path.size() + 1);
    g_slots[i].state.store(kLive);
    return i;
  }
  return -1;
}

void remove_live_temporary(int slot) {
  if (slot >= 0) g_slots[slot].state.store(kFree);
}

void unlink_live_temporaries() noexcept {
  for (Slot& slot : g_slots)
    if (slot.state.load() == kLive) ::unlink(slot.path);
}

}  // namespace tuner::app
